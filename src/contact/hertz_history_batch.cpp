#include "contact/hertz_history_batch.hpp"

namespace vibro::inline contact {

namespace {

[[gnu::target_clones("avx512f", "avx2", "sse4.1", "default")]] void block_update(
    const Material& mat, double dt, std::size_t n, ContactBlock& b) {
  hertz_history_block_body<true>(mat, dt, n, b);
}

[[gnu::target_clones("avx512f", "avx2", "sse4.1", "default")]] void block_setup(const Material& mat,
                                                                                double dt,
                                                                                std::size_t n,
                                                                                ContactBlock& b) {
  hertz_history_block_body<false>(mat, dt, n, b);
}

}  // namespace

void hertz_history_block(const Material& mat, double dt, bool update_history, std::size_t n,
                         ContactBlock& b) {
  if (update_history) {
    block_update(mat, dt, n, b);
  } else {
    block_setup(mat, dt, n, b);
  }
}

}  // namespace vibro::contact
