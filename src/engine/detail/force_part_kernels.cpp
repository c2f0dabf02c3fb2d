#include "engine/detail/force_part_kernels.hpp"

namespace vibro::inline engine::inline detail {

[[gnu::target_clones("avx512f", "avx2", "default")]] void sum_force_parts_flat(
    std::size_t count, double* __restrict f, double* __restrict t, const double* __restrict f_pair,
    const double* __restrict f_wall, const double* __restrict gravity,
    const double* __restrict t_pair, const double* __restrict t_wall) {
  for (std::size_t k = 0; k < count; ++k) {
    f[k] = (f_pair[k] + f_wall[k]) + gravity[k];
    t[k] = t_pair[k] + t_wall[k];
  }
}

}  // namespace vibro::engine::detail
