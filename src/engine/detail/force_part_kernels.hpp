#pragma once
// The sum of the per-grain force parts that the engine keeps apart when the energy ledger is on
// (pair and wall forces and torques), for the particles the ledger's kick does not visit (body
// members) and the threads. Raw arrays of 3 doubles per grain; the same operations in the same
// order as the per-grain Vec3 expressions they replace, so the results are the same bits.
#include <cstddef>

namespace vibro::inline engine::inline detail {

// For k < count (3 per grain): f[k] = (f_pair[k] + f_wall[k]) + gravity[k],
// t[k] = t_pair[k] + t_wall[k].
void sum_force_parts_flat(std::size_t count, double* f, double* t, const double* f_pair,
                          const double* f_wall, const double* gravity, const double* t_pair,
                          const double* t_wall);

}  // namespace vibro::engine::detail
