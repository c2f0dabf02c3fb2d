#include "engine/force_part_kernels.hpp"

namespace vibro {

[[gnu::target_clones("avx512f", "avx2", "default")]] void sum_force_parts_flat(
    std::size_t count, double* __restrict f, double* __restrict t,
    const double* __restrict f_pair, const double* __restrict f_wall,
    const double* __restrict gravity, const double* __restrict t_pair,
    const double* __restrict t_wall) {
  for (std::size_t k = 0; k < count; ++k) {
    f[k] = (f_pair[k] + f_wall[k]) + gravity[k];
    t[k] = t_pair[k] + t_wall[k];
  }
}

namespace {

inline double dot_of_sums(const double* a, const double* a_prev, const double* b,
                          const double* b_prev) {
  const double x = (a_prev[0] + a[0]) * (b_prev[0] + b[0]);
  const double y = (a_prev[1] + a[1]) * (b_prev[1] + b[1]);
  const double z = (a_prev[2] + a[2]) * (b_prev[2] + b[2]);
  return (x + y) + z;
}

}  // namespace

void add_ledger_terms(std::size_t i_begin, std::size_t i_end, const LedgerArrays& a,
                      double works[3]) {
  double w0 = works[0], w1 = works[1], w2 = works[2];
  const double g0 = a.gravity[0], g1 = a.gravity[1], g2 = a.gravity[2];
  for (std::size_t i = i_begin; i < i_end; ++i) {
    if (a.body_of && a.body_of[i] >= 0) continue;
    const std::size_t c = 3 * i;
    const double* v = a.v + c;
    const double* vp = a.v_prev + c;
    const double* w = a.w + c;
    const double* wp = a.w_prev + c;
    w0 += dot_of_sums(a.f_pair + c, a.f_pair_prev + c, v, vp) +
          dot_of_sums(a.t_pair + c, a.t_pair_prev + c, w, wp);
    w1 += dot_of_sums(a.f_wall + c, a.f_wall_prev + c, v, vp) +
          dot_of_sums(a.t_wall + c, a.t_wall_prev + c, w, wp);
    const double gv = (g0 * (vp[0] + v[0]) + g1 * (vp[1] + v[1])) + g2 * (vp[2] + v[2]);
    w2 += 2.0 * a.mass[i] * gv;
  }
  works[0] = w0;
  works[1] = w1;
  works[2] = w2;
}

}  // namespace vibro
