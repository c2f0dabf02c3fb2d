#pragma once
// <mu>: the fraction of time the top plate touches the particle (z_t - z <= l0), measured after
// the transient, with a check of its own numerical convergence and a classification of the motion.
#include <cstdint>
#include <string>

#include "twoblock/two_block_model.hpp"

namespace vibro::twoblock {

struct MeasureSettings {
  int transient_periods = 40;         // the transient lasts at least this many drive periods,
  double max_transient_time = 600.0;  // at most this long (time units; the relaxation is a time,
                                      // not a number of periods), and it ends early once the
                                      // return map is periodic or the contact stays closed
  int measure_periods = 40;           // averaging window (rounded up to a multiple of the orbit)
  int irregular_periods = 400;        // longer window used when the motion is irregular
  double tolerance = 1e-9;            // relative error; absolute error = tolerance * length scale
  double convergence_threshold = 1e-4;
  int max_orbit_period = 8;
  bool check_convergence = true;  // run the doubled duration and the halved tolerance
  // The most integration steps (plus located contact events) one run of one case may take; a
  // case beyond is refused (InputError naming A, F_P and f) instead of running for hours. The
  // seed's figures need ~1e5 a run.
  std::uint64_t max_steps = 20'000'000;
};

// kContact: the contact stayed closed through the transient's last stretch and the window
// (mu = 1 exactly); kPeriodic: a p-cycle of the return map; kIrregular: neither.
enum class Regime { kContact, kPeriodic, kIrregular };

struct MuResult {
  double mu = 0.0;
  double mu_error = 0.0;  // standard error of the mean (batch means); 0 for periodic orbits
  Regime regime = Regime::kIrregular;
  int orbit_period = 0;         // in drive periods; 0 when irregular
  bool converged = false;       // both checks below under the threshold
  double dmu_duration = -1.0;   // |mu(2 T_meas) - mu(T_meas)|; -1 when not checked
  double dmu_tolerance = -1.0;  // |mu(tol / 2) - mu(tol)|; -1 when not checked
  int transient_periods = 0;    // actually used
  int measured_periods = 0;     // length of the window behind mu
  std::uint64_t steps = 0;      // accepted integrator steps, all runs together
};

std::string regime_name(const MuResult& r);  // "contact", "periodic-p", "irregular"

MuResult measure_mu(const TwoBlockParameters& p, const MeasureSettings& s);

}  // namespace vibro::twoblock
