#pragma once
// Runtime sanity of a DEM run, checked at every observation (run/dem_run.cpp): a blow-up
// that stays finite (a drive or damping the time step cannot resolve) must end the run with
// exit 1, not pass as a result. Two checks, both O(N):
// - speed: no free grain may move faster than
//     v_cap(t) = 10 v_ref + |g| (t - t_start),
//   v_ref = max(time.max_impact_velocity, the fastest grain at the start, the walls' peak speed
//   2 pi f A). A grain gains speed from gravity (at most |g| per second of fall) and from the walls
//   (an impact with a wall moving at V adds at most 2 V, and dissipative contacts keep a bed
//   within a few V of the walls); the factor 10 leaves that margin and more. dt was checked only
//   for impacts up to max_impact_velocity, so a grain past v_cap is no longer resolved anyway.
// - container: in a rheometer, every free grain and the lid stay inside the container's bounding
//   box (radius R, height H, widened by a grain diameter and the drive's amplitude).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/dem_config.hpp"
#include "state/particle_state.hpp"

namespace vibro::observe {

struct SanityLimits {
  double reference_speed_m_s = 0.0;  // v_ref
  double gravity_m_s2 = 0.0;         // |g|
  double start_time_s = 0.0;
  bool boxed = false;  // the container bounding box applies (rheometer)
  double box_radius_m = 0.0, box_zmin_m = 0.0, box_zmax_m = 0.0;
};

// Limits for a run whose free grains (`grains`, indices into `p`) are in their start state at
// time `t_s` (a fresh run's t = 0, or the resumed state).
SanityLimits sanity_limits(const config::DemConfig& c, const ParticleState& p,
                           const std::vector<std::size_t>& grains, double t_s);

// The vane's tip speed |Omega| r_tip against time.max_impact_velocity, as the walls' peak speed
// 2 pi f A is checked at parse time (config/parse_sections.cpp): the vane's speed is not known in
// advance, so it is checked at every observation. A vane past it spins up without bound (a torque
// the bed cannot hold) and hits grains faster than dt resolves. RuntimeFailure naming both.
void check_vane_speed(double omega_rad_s, double tip_radius_m, double max_impact_velocity_m_s,
                      std::int64_t step, double t_s);

// The lid must carry its weight before the window starts: `mean_force_n` is the mean contact force
// on the lid over the transient [0, t0) (`samples` observations; a resumed run's include those
// before its checkpoint, run/run_state.hpp), `weight_n` the lid's weight M |g|. A ratio below
// kLidLoadMinRatio (a lid still falling onto, or bouncing off, the bed) ends the run with
// RuntimeFailure naming the lid's z and velocity, the force and the weight. Healthy runs: 0.88
// .. 1.12 (examples/rheometer_short.yaml shortened to a 0.02 s transient, and the smoke scale's 12
// vane runs of workflow/config/smoke.yaml: A 14/58 um, f 50/150/400 Hz, p 31/92 Pa, transient 0.02
// s), so 0.5 leaves a wide margin both ways: a falling lid carries 0.
constexpr double kLidLoadMinRatio = 0.5;
// `t0_what` names where t0 comes from ("time.transient", or the adaptive window's detected
// transient); a NaN `lid_vz_m_s` is not reported.
void check_lid_load(double mean_force_n, double weight_n, std::size_t samples, double lid_z_m,
                    double lid_vz_m_s, double t0_s, const std::string& t0_what);

// RuntimeFailure naming the grain (or the lid), its value and the limit, if a check fails.
void check_sanity(const SanityLimits& limits, const ParticleState& p,
                  const std::vector<std::size_t>& grains, std::int64_t step, double t_s,
                  std::optional<double> lid_z_m);

}  // namespace vibro::observe
