#pragma once
// The adaptive measuring window in the run loop (time.adaptive; docs/statistics.md, "Adaptive
// windows"): at each check step the rule (observe/autocorrelation: check_adaptive_window) on the
// target series from t = 0, which RunObservables keeps (RunObservables::adaptive_series); the
// decision that stops the run; and what /summary and stderr say about it.
//
// The check is a function of the series so far and of the step only, so a resumed run that
// asks again at its checkpoint's step gets the answer the interrupted run got there: a run
// checkpointed at its stopping step stops again at once, with the same bits.
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "config/dem_config.hpp"
#include "observe/autocorrelation.hpp"
#include "observe/run_observables.hpp"

namespace vibro::observe {

// The rule of config.adaptive: its targets in the order K, omega ("K" and "omega" as
// RunObservables::adaptive_series names them; a quantity the run does not record was dropped by
// the config parser).
AdaptiveRule adaptive_rule(const config::AdaptiveWindowSpec& spec);

class AdaptiveWindow {
 public:
  // `observe_every` samples a step count apart, the first at step 0 (t = 0).
  AdaptiveWindow(AdaptiveRule rule, double dt_s, std::int64_t observe_every);
  explicit AdaptiveWindow(const config::DemConfig& config);

  // The check steps: each check time's nearest step (adaptive_check_times), the last one the
  // cap's, llround(cap / dt): the run's last step.
  const std::vector<std::int64_t>& check_steps() const { return check_steps_; }
  bool due(std::int64_t step) const;
  // The check at `step` (a due one; InputError otherwise) on every sample up to and including
  // it (series[i]: target i's from t = 0); true: the run stops here.
  bool check_series(std::int64_t step, const std::vector<std::span<const double>>& series);
  bool check(std::int64_t step, const RunObservables& observables);

  bool stopped() const { return stop_.has_value(); }
  // After the stop: the window's first sample (the detected t0) and the stopping decision.
  std::size_t window_start() const;
  const AdaptiveDecision& decision() const;
  std::int64_t stop_step() const { return stop_step_; }

  // /summary: adaptive_window (1), adaptive_cap_s, adaptive_stop_time_s, adaptive_fraction_steps
  // (stop step / cap step), adaptive_checks, adaptive_t0_s and per target Q: adaptive_Q_target,
  // _mean, _stderr (autocorrelation s.e.), _rel_err, _n_eff, _t_eq_s (its own transient); the
  // string adaptive_stopped_by: "targets" or "cap".
  void add_summary(std::map<std::string, double>& v,
                   std::map<std::string, std::string>& strings) const;
  // The one line on stderr at the stop.
  std::string stop_line() const;

 private:
  double seconds_at_sample(std::size_t sample) const;

  AdaptiveRule rule_;
  double dt_s_;
  std::int64_t observe_every_;
  std::vector<std::int64_t> check_steps_;
  std::vector<double> check_times_;
  std::optional<AdaptiveDecision> stop_;
  std::int64_t stop_step_ = -1;
  std::size_t stop_check_ = 0;  // index of the stopping check
};

}  // namespace vibro::observe
