#pragma once
// Loops over the per-grain force parts that the engine keeps apart when the energy ledger is on
// (pair and wall forces and torques, this step's and the previous step's): their sum into the
// force, and the ledger's works. Raw arrays of 3 doubles per grain; the same operations in the
// same order as the per-grain Vec3 expressions they replace (Eigen's 3-vector dot product is
// (a0 b0 + a1 b1) + a2 b2), so the results are the same bits.
#include <cstddef>

namespace vibro {

// For k < count (3 per grain): f[k] = (f_pair[k] + f_wall[k]) + gravity[k],
// t[k] = t_pair[k] + t_wall[k].
void sum_force_parts_flat(std::size_t count, double* f, double* t, const double* f_pair,
                          const double* f_wall, const double* gravity, const double* t_pair,
                          const double* t_wall);

// The arrays of one ledger step: velocities and force parts now and one step before.
struct LedgerArrays {
  const double *v, *v_prev, *w, *w_prev;
  const double *f_pair, *f_pair_prev, *t_pair, *t_pair_prev;
  const double *f_wall, *f_wall_prev, *t_wall, *t_wall_prev;
  const double* mass;  // per grain [kg]
  const int* body_of;  // per grain, -1 for a free grain (others are skipped); may be null: all free
  double gravity[3];   // [m/s^2]
};

namespace detail {
inline double dot_of_sums(const double* a, const double* a_prev, const double* b,
                          const double* b_prev) {
  const double x = (a_prev[0] + a[0]) * (b_prev[0] + b[0]);
  const double y = (a_prev[1] + a[1]) * (b_prev[1] + b[1]);
  const double z = (a_prev[2] + a[2]) * (b_prev[2] + b[2]);
  return (x + y) + z;
}
}  // namespace detail

// Grain i's ledger terms (before the factor dt/4): terms[0] = (F_pair' + F_pair).(v' + v) +
// (T_pair' + T_pair).(w' + w), terms[1] the same with the wall parts, terms[2] =
// 2 m g.(v' + v). Body members are not skipped here.
inline void grain_ledger_terms(const LedgerArrays& a, std::size_t i, double terms[3]) {
  const std::size_t c = 3 * i;
  const double *v = a.v + c, *vp = a.v_prev + c, *w = a.w + c, *wp = a.w_prev + c;
  terms[0] = detail::dot_of_sums(a.f_pair + c, a.f_pair_prev + c, v, vp) +
             detail::dot_of_sums(a.t_pair + c, a.t_pair_prev + c, w, wp);
  terms[1] = detail::dot_of_sums(a.f_wall + c, a.f_wall_prev + c, v, vp) +
             detail::dot_of_sums(a.t_wall + c, a.t_wall_prev + c, w, wp);
  const double gv = (a.gravity[0] * (vp[0] + v[0]) + a.gravity[1] * (vp[1] + v[1])) +
                    a.gravity[2] * (vp[2] + v[2]);
  terms[2] = 2.0 * a.mass[i] * gv;
}

// Adds, over the free grains of [i_begin, i_end) in order, their ledger terms to works.
void add_ledger_terms(std::size_t i_begin, std::size_t i_end, const LedgerArrays& a,
                      double works[3]);

}  // namespace vibro
