#include "engine/detail/force_part_kernels.hpp"

namespace vibro {

[[gnu::target_clones("avx512f", "avx2", "default")]] void sum_force_parts_flat(
    std::size_t count, double* __restrict f, double* __restrict t, const double* __restrict f_pair,
    const double* __restrict f_wall, const double* __restrict gravity,
    const double* __restrict t_pair, const double* __restrict t_wall) {
  for (std::size_t k = 0; k < count; ++k) {
    f[k] = (f_pair[k] + f_wall[k]) + gravity[k];
    t[k] = t_pair[k] + t_wall[k];
  }
}

void add_ledger_terms(std::size_t i_begin, std::size_t i_end, const LedgerArrays& a,
                      double works[3]) {
  double w0 = works[0], w1 = works[1], w2 = works[2];
  for (std::size_t i = i_begin; i < i_end; ++i) {
    if (a.body_of && a.body_of[i] >= 0) continue;
    double terms[3];
    grain_ledger_terms(a, i, terms);
    w0 += terms[0];
    w1 += terms[1];
    w2 += terms[2];
  }
  works[0] = w0;
  works[1] = w1;
  works[2] = w2;
}

}  // namespace vibro
