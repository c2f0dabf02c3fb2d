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
  const double* mass;   // per grain [kg]
  const int* body_of;   // per grain, -1 for a free grain (others are skipped); may be null: all free
  double gravity[3];    // [m/s^2]
};

// Adds, over grains [i_begin, i_end) in order, the ledger's terms (before the factor dt/4):
// works[0] += (F_pair' + F_pair).(v' + v) + (T_pair' + T_pair).(w' + w), works[1] the same
// with the wall parts, works[2] += 2 m g.(v' + v).
void add_ledger_terms(std::size_t i_begin, std::size_t i_end, const LedgerArrays& a,
                      double works[3]);

}  // namespace vibro
