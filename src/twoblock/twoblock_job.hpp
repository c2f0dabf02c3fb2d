#pragma once
// The jobs behind `vibro twoblock`: a configuration in, a result table out (no file I/O here).
#include "twoblock/result_table.hpp"
#include "twoblock/twoblock_config.hpp"

namespace vibro::twoblock {

// Frequencies of the sweep at (A, F_P): the listed f, or f = sqrt(Gamma F_P / A).
std::vector<double> sweep_frequencies(const TwoBlockConfig& c, double amplitude, double force);

// <mu> at every (A, F_P, sweep value). Columns: A, F_P, f, Gamma, mu, mu_err, regime,
// orbit_period, converged, dmu_duration, dmu_tolerance, transient_periods, measured_periods.
ResultTable run_mu_sweep(const TwoBlockConfig& c);

// mu_min at every (A, F_P). Columns: A, F_P, f_min, Gamma_min, mu_min, mu_err, regime,
// orbit_period, converged, dmu_duration, dmu_tolerance, at_sweep_edge, refined, evaluations.
ResultTable run_mu_min(const TwoBlockConfig& c);

// One-particle kinetic energy at every (A, gamma0, f). Columns: A, gamma0, alpha, f, gamma,
// energy, energy_analytic (beta = 1; NaN otherwise), drel_duration, drel_tolerance.
ResultTable run_one_particle(const TwoBlockConfig& c);

}  // namespace vibro::twoblock
