#include "apps/work_budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include "core/errors.hpp"

namespace vibro::apps {

void check_work_budget(const config::DemConfig& c) {
  const char* env = std::getenv("VIBRO_MAX_PARTICLE_STEPS");
  if (env == nullptr || *env == '\0') return;
  const double budget = std::strtod(env, nullptr);
  double grains = 0.0, steps = static_cast<double>(c.steps);
  if (c.kind == "particles") {
    grains = static_cast<double>(c.particles.size());
  } else if (c.kind == "shaken_box") {
    grains = static_cast<double>(c.box.count);
    steps += c.box.settle_time_s / c.dt_s;
  } else {
    const config::RheometerSpec& r = c.rheo;
    grains = static_cast<double>(r.count + r.lid_count + r.vane_long * r.vane_high);
    if (r.packing_path.empty()) {
      steps += (r.settle_time_s + r.compact_time_s + 1.0 / r.compact_frequency_hz +
                r.rest_time_s + r.lid_settle_time_s) / c.dt_s;
    }
  }
  const double work = std::max(1.0, grains) * steps;
  if (!(work <= budget)) {
    std::ostringstream s;
    s << "the run needs " << work << " particle-steps (" << grains << " particles, " << steps
      << " steps), above VIBRO_MAX_PARTICLE_STEPS = " << budget
      << " (a test budget; unset it for real runs)";
    throw InputError(s.str());
  }
}

void check_work_budget(const twoblock::TwoBlockConfig& c) {
  const char* env = std::getenv("VIBRO_MAX_TWOBLOCK_PERIODS");
  if (env == nullptr || *env == '\0') return;
  const double budget = std::strtod(env, nullptr);
  const bool one_particle = c.kind == twoblock::ModelKind::kOneParticle;
  const std::size_t per_point =
      one_particle ? c.gamma0_values.size() : std::max<std::size_t>(1, c.forces.size());
  const double cases = static_cast<double>(c.sweep_values.size()) *
                       static_cast<double>(c.amplitudes.size()) * static_cast<double>(per_point);
  const int periods = one_particle ? c.energy.transient_periods + c.energy.measure_periods
                                   : c.measure.transient_periods + c.measure.measure_periods;
  const double work = cases * periods;
  if (!(work <= budget)) {
    std::ostringstream s;
    s << "the job needs " << work << " drive periods (" << cases << " cases x " << periods
      << " periods), above VIBRO_MAX_TWOBLOCK_PERIODS = " << budget
      << " (a test budget; unset it for real runs)";
    throw InputError(s.str());
  }
}

}  // namespace vibro::apps
