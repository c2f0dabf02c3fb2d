#include "twoblock/mu_measurement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "twoblock/event_locating_integrator.hpp"
#include "twoblock/return_map.hpp"

namespace vibro::twoblock {
namespace {

// Return-map threshold: orbit points closer than this (in units of the motion's scales) count as
// equal. It must sit well above the integration error and well below the 1e-4 target on <mu>.
double orbit_threshold(double tolerance) { return std::max(1e-8, 1e3 * tolerance); }

std::string step_limit_refusal(const TwoBlockParameters& p, std::uint64_t max_steps) {
  std::ostringstream s;
  s << "twoblock: the case A = " << p.amplitude << ", F_P = " << p.force_p
    << ", f = " << p.frequency << " needs more than " << max_steps
    << " integration steps, expected fewer (refused; the drive frequency is far from the "
       "springs' natural frequency, or max_transient_time spans too many periods): change the "
       "sweep or the model for that case";
  return s.str();
}

// Drives one integration and records, per drive period, the contact fraction and the
// dimensionless state at the period's end.
class PeriodRecorder {
 public:
  PeriodRecorder(const TwoBlockParameters& p, double tolerance, std::uint64_t max_steps)
      : period_(p.period()),
        length_(two_block_length_scale(p)),
        velocity_(length_ * p.angular_frequency()),
        integrator_(TwoBlockSystem(p), tolerance * length_, tolerance, period_ / 40.0) {
    integrator_.set_step_limit(max_steps, step_limit_refusal(p, max_steps));
    integrator_.reset(two_block_rest_state(p), 0.0);
  }

  void advance_period() {
    ++periods_;
    // n T rather than a running sum, so that period ends carry no accumulated rounding.
    const double closed = integrator_.advance_to(static_cast<double>(periods_) * period_);
    fractions_.push_back(closed / period_);
    const std::uint64_t events = integrator_.contact_event_count();
    quiet_periods_ = events == last_events_ ? quiet_periods_ + 1 : 0;
    last_events_ = events;
    closed_ = integrator_.contact_closed();
    const TwoBlockState x = integrator_.state();
    samples_.push_back({x[kParticleX] / length_, x[kParticleV] / velocity_, x[kTopX] / length_,
                        x[kTopV] / velocity_});
  }

  int periods() const { return periods_; }
  double period() const { return period_; }
  // Periods in a row, up to now, in which the contact neither opened nor closed.
  int quiet_periods() const { return quiet_periods_; }
  bool closed() const { return closed_; }
  const std::vector<double>& fractions() const { return fractions_; }
  const std::vector<ReturnMapPoint>& samples() const { return samples_; }
  std::uint64_t steps() const { return integrator_.step_count(); }

  double mean_fraction(std::size_t first) const {
    double total = 0.0;
    for (std::size_t k = first; k < fractions_.size(); ++k) total += fractions_[k];
    return total / static_cast<double>(fractions_.size() - first);
  }

 private:
  double period_;
  double length_;
  double velocity_;
  EventLocatingIntegrator<TwoBlockSystem, TwoBlockState> integrator_;
  int periods_ = 0;
  int quiet_periods_ = 0;
  std::uint64_t last_events_ = 0;
  bool closed_ = false;
  std::vector<double> fractions_;
  std::vector<ReturnMapPoint> samples_;
};

struct Window {
  std::size_t first = 0;  // index of the first measured period
  int orbit_period = 0;
  bool steady_contact = false;  // no contact event in the whole window
};

// Transient (stopping early on a periodic return map) followed by the measurement window.
Window run_transient_and_window(PeriodRecorder& run, const MeasureSettings& s) {
  const double threshold = orbit_threshold(s.tolerance);
  const auto window = static_cast<std::size_t>(2 * s.max_orbit_period);
  const int max_transient = std::max(
      s.transient_periods, static_cast<int>(std::ceil(s.max_transient_time / run.period())));
  int orbit = 0;
  while (run.periods() < max_transient) {
    run.advance_period();
    if (run.periods() < s.transient_periods) continue;
    // Permanent contact for a whole minimum transient: the decaying transient cannot open the
    // contact later, and <mu> is exactly 1 whatever is left of it. (A long separation is no such
    // sign: F_P always brings the plate back.)
    if (run.closed() && run.quiet_periods() >= s.transient_periods) break;
    orbit = detect_orbit_period(run.samples(), s.max_orbit_period, threshold, window);
    if (orbit > 0) break;
  }
  Window w;
  w.first = run.fractions().size();
  int length = s.measure_periods;
  if (orbit > 0) length = ((length + orbit - 1) / orbit) * orbit;
  for (int k = 0; k < length; ++k) run.advance_period();
  const std::size_t measured = run.fractions().size() - w.first;
  w.orbit_period = detect_orbit_period(run.samples(), s.max_orbit_period, threshold, measured);
  w.steady_contact =
      run.closed() && run.quiet_periods() >= static_cast<int>(measured) + s.transient_periods;
  return w;
}

}  // namespace

std::string regime_name(const MuResult& r) {
  switch (r.regime) {
    case Regime::kContact:
      return "contact";
    case Regime::kPeriodic:
      return "periodic-" + std::to_string(r.orbit_period);
    case Regime::kIrregular:
      break;
  }
  return "irregular";
}

MuResult measure_mu(const TwoBlockParameters& p, const MeasureSettings& s) {
  MuResult out;
  PeriodRecorder run(p, s.tolerance, s.max_steps);
  const Window w = run_transient_and_window(run, s);
  out.transient_periods = static_cast<int>(w.first);
  const double mu_window = run.mean_fraction(w.first);
  const auto window_length = static_cast<int>(run.fractions().size() - w.first);

  if (w.steady_contact) {
    out.regime = Regime::kContact;
    out.mu = mu_window;
    out.measured_periods = window_length;
  } else if (w.orbit_period > 0) {
    out.regime = Regime::kPeriodic;
    out.orbit_period = w.orbit_period;
    out.mu = mu_window;
    out.measured_periods = window_length;
  } else {
    out.regime = Regime::kIrregular;
  }

  if (s.check_convergence) {
    // Doubling the duration: extend the same run by as many periods again.
    for (int k = 0; k < window_length; ++k) run.advance_period();
    const double mu_doubled = run.mean_fraction(w.first);
    out.dmu_duration = std::abs(mu_doubled - mu_window);
    // Halving the tolerance: an independent run, same procedure.
    MeasureSettings finer = s;
    finer.tolerance = 0.5 * s.tolerance;
    PeriodRecorder fine_run(p, finer.tolerance, finer.max_steps);
    const Window fw = run_transient_and_window(fine_run, finer);
    out.dmu_tolerance = std::abs(fine_run.mean_fraction(fw.first) - mu_window);
    out.steps += fine_run.steps();
    out.converged =
        out.dmu_duration < s.convergence_threshold && out.dmu_tolerance < s.convergence_threshold;
    if (out.regime != Regime::kIrregular) out.mu = mu_doubled;
    out.measured_periods = 2 * window_length;
  }

  if (out.regime == Regime::kIrregular) {
    // No orbit to lock onto: average over a long window and quote the batch-means error.
    while (run.periods() - static_cast<int>(w.first) < s.irregular_periods) run.advance_period();
    const BatchEstimate e = batch_mean(run.fractions(), w.first, 20);
    out.mu = e.mean;
    out.mu_error = e.standard_error;
    out.measured_periods = run.periods() - static_cast<int>(w.first);
  }
  out.steps += run.steps();
  return out;
}

}  // namespace vibro::twoblock
