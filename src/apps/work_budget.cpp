#include "apps/work_budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

namespace vibro::apps {

void check_work_budget(const config::DemConfig& c, double budget) {
  if (!(budget >= 0.0)) return;
  double grains = 0.0, steps = static_cast<double>(c.steps);
  if (c.kind == config::SceneKind::kParticles) {
    grains = static_cast<double>(c.particles.size());
  } else if (c.kind == config::SceneKind::kShakenBox) {
    grains = static_cast<double>(c.box.count);
    steps += c.box.settle_time_s / c.dt_s;
  } else {
    const config::RheometerSpec& r = c.rheo;
    grains = static_cast<double>(r.count + r.lid_count + r.vane_long * r.vane_high);
    if (r.packing_path.empty()) {
      steps += (r.settle_time_s + r.compact_time_s + 1.0 / r.compact_frequency_hz + r.rest_time_s +
                r.lid_settle_time_s) /
               c.dt_s;
    }
  }
  const double work = std::max(1.0, grains) * steps;
  if (!(work <= budget)) {
    std::ostringstream s;
    s << "the run needs " << work << " particle-steps (" << grains << " particles, " << steps
      << " steps), above --test-max-particle-steps = " << budget
      << " (a test budget; leave it out for real runs)";
    throw InputError(s.str());
  }
}

void check_work_budget(const twoblock::TwoBlockConfig& c, double budget) {
  if (!(budget >= 0.0)) return;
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
      << " periods), above --test-max-twoblock-periods = " << budget
      << " (a test budget; leave it out for real runs)";
    throw InputError(s.str());
  }
}

void TestHooks::apply() const { io::inject_rename_failure_for(fail_rename); }

void add_test_hooks(CLI::App* sub, TestHooks& hooks, bool particle_steps, bool twoblock_periods,
                    bool stop_after_step) {
  // An empty group hides an option from --help: these are for the test suite only.
  sub->add_option("--test-fail-rename", hooks.fail_rename,
                  "Test hook: fail the final rename of outputs with this file name")
      ->group("");
  if (particle_steps) {
    sub->add_option("--test-max-particle-steps", hooks.max_particle_steps,
                    "Test hook: refuse a run of more particle-steps")
        ->group("");
  }
  if (twoblock_periods) {
    sub->add_option("--test-max-twoblock-periods", hooks.max_twoblock_periods,
                    "Test hook: refuse a job of more drive periods")
        ->group("");
  }
  if (stop_after_step) {
    sub->add_option("--test-stop-after-step", hooks.stop_after_step,
                    "Test hook: SIGKILL right after this step of the measuring run")
        ->group("")
        ->check(CLI::NonNegativeNumber);
  }
}

}  // namespace vibro::apps
