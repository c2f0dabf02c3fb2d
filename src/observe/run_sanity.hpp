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

// RuntimeFailure naming the grain (or the lid), its value and the limit, if a check fails.
void check_sanity(const SanityLimits& limits, const ParticleState& p,
                  const std::vector<std::size_t>& grains, std::int64_t step, double t_s,
                  std::optional<double> lid_z_m);

}  // namespace vibro::observe
