#include "observe/adaptive_window.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/errors.hpp"

namespace vibro::observe {

AdaptiveRule adaptive_rule(const config::AdaptiveWindowSpec& spec) {
  AdaptiveRule rule;
  rule.min_time_s = spec.min_time_s;
  rule.check_every_s = spec.check_every_s;
  rule.cap_s = spec.cap_s;
  rule.min_n_eff = spec.min_n_eff;
  rule.max_transient_fraction = spec.max_transient_fraction;
  if (spec.target_k > 0.0) rule.targets.push_back({"K", spec.target_k});
  if (spec.target_omega > 0.0) rule.targets.push_back({"omega", spec.target_omega});
  return rule;
}

AdaptiveWindow::AdaptiveWindow(AdaptiveRule rule, double dt_s, std::int64_t observe_every)
    : rule_(std::move(rule)), dt_s_(dt_s), observe_every_(observe_every) {
  if (!(dt_s_ > 0.0) || observe_every_ < 1) {
    throw InputError("adaptive window: dt and the observing interval must be positive");
  }
  for (const double t : adaptive_check_times(rule_)) {
    // The nearest step, as for output.snapshots; the config keeps checks a step apart, and a
    // check time that still shares a step with the previous one (round-off) is that check.
    const std::int64_t step = std::llround(t / dt_s_);
    if (!check_steps_.empty() && step <= check_steps_.back()) {
      check_times_.back() = t;
      continue;
    }
    check_steps_.push_back(step);
    check_times_.push_back(t);
  }
}

AdaptiveWindow::AdaptiveWindow(const config::DemConfig& config)
    : AdaptiveWindow(adaptive_rule(config.adaptive), config.dt_s, config.observe_every) {}

bool AdaptiveWindow::due(std::int64_t step) const {
  return std::binary_search(check_steps_.begin(), check_steps_.end(), step);
}

bool AdaptiveWindow::check_series(std::int64_t step,
                                  const std::vector<std::span<const double>>& series) {
  const auto it = std::lower_bound(check_steps_.begin(), check_steps_.end(), step);
  if (it == check_steps_.end() || *it != step) {
    throw InputError("adaptive window: step " + std::to_string(step) + " is no check step");
  }
  const auto j = static_cast<std::size_t>(it - check_steps_.begin());
  // Samples at steps 0, observe_every, ... <= step: what the run has observed by now (a series
  // handed in longer, as from a finished run's file, is cut there).
  const auto n = static_cast<std::size_t>(step / observe_every_) + 1;
  std::vector<std::span<const double>> so_far;
  for (const std::span<const double>& s : series) so_far.push_back(s.first(std::min(n, s.size())));
  AdaptiveDecision d = check_adaptive_window(rule_, so_far, check_times_[j]);
  if (!d.stop) return false;
  stop_ = std::move(d);
  stop_step_ = step;
  stop_check_ = j;
  return true;
}

bool AdaptiveWindow::check(std::int64_t step, const RunObservables& observables) {
  std::vector<std::span<const double>> series;
  for (const AdaptiveTarget& t : rule_.targets)
    series.push_back(observables.adaptive_series(t.name));
  return check_series(step, series);
}

std::size_t AdaptiveWindow::window_start() const { return decision().t0; }

const AdaptiveDecision& AdaptiveWindow::decision() const {
  if (!stop_) throw RuntimeFailure("adaptive window: the run ended without a stopping check");
  return *stop_;
}

double AdaptiveWindow::seconds_at_sample(std::size_t sample) const {
  // As the run's clock (Simulation::time) gives the sample's time: its step times dt.
  return static_cast<double>(static_cast<std::int64_t>(sample) * observe_every_) * dt_s_;
}

void AdaptiveWindow::add_summary(std::map<std::string, double>& v,
                                 std::map<std::string, std::string>& strings) const {
  const AdaptiveDecision& d = decision();
  v["adaptive_window"] = 1.0;
  v["adaptive_cap_s"] = rule_.cap_s;
  v["adaptive_stop_time_s"] = static_cast<double>(stop_step_) * dt_s_;
  v["adaptive_fraction_steps"] =
      static_cast<double>(stop_step_) / static_cast<double>(check_steps_.back());
  v["adaptive_checks"] = static_cast<double>(stop_check_ + 1);
  v["adaptive_t0_s"] = seconds_at_sample(d.t0);
  strings["adaptive_stopped_by"] = d.at_cap ? "cap" : "targets";
  for (std::size_t i = 0; i < d.quantities.size(); ++i) {
    const AdaptiveQuantity& q = d.quantities[i];
    const std::string p = "adaptive_" + q.name + "_";
    v[p + "target"] = rule_.targets[i].relative_error;
    v[p + "mean"] = q.window.mean;
    v[p + "stderr"] = q.window.std_error;
    v[p + "rel_err"] = q.relative_error;
    v[p + "n_eff"] = q.window.n_eff;
    v[p + "t_eq_s"] = seconds_at_sample(q.t_eq);
  }
}

std::string AdaptiveWindow::stop_line() const {
  const AdaptiveDecision& d = decision();
  std::ostringstream s;
  s << std::setprecision(4) << "adaptive window: stopped by the " << (d.at_cap ? "cap" : "targets")
    << " at t = " << static_cast<double>(stop_step_) * dt_s_ << " s (step " << stop_step_ << ", "
    << 100.0 * static_cast<double>(stop_step_) / static_cast<double>(check_steps_.back())
    << " % of the cap " << rule_.cap_s << " s, check " << stop_check_ + 1 << " of "
    << check_steps_.size() << "); window [" << seconds_at_sample(d.t0) << ", "
    << static_cast<double>(stop_step_) * dt_s_ << "] s:";
  for (std::size_t i = 0; i < d.quantities.size(); ++i) {
    const AdaptiveQuantity& q = d.quantities[i];
    s << (i ? "," : "") << " " << q.name << " = " << q.window.mean
      << (q.name == "omega" ? " deg/s" : " J") << " +- " << 100.0 * q.relative_error
      << " % (target " << 100.0 * rule_.targets[i].relative_error << " %, N_eff " << q.window.n_eff
      << (q.reached ? "" : ", not reached") << ")";
  }
  return s.str();
}

}  // namespace vibro::observe
