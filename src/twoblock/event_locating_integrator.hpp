#pragma once
// Adaptive Dormand-Prince 5(4) integration with dense output for piecewise-smooth systems whose
// right-hand side has kinks on the zero sets of a few "gap" functions (one-sided springs).
//
// After every accepted step the gaps are evaluated at the step end; a change of side is located
// on the dense-output interpolant with TOMS 748, and the stepper is restarted exactly there so that
// no later step straddles the kink. The time spent with the contact gap <= 0 is accumulated from
// the located crossing times, so <mu> does not carry the O(step) error of sampling an indicator.
//
// Requirements on System: a type State (std::array<double, N>), kGapCount, kContactGap,
// operator()(const State&, State&, double t) and gaps(const State&, double t).
#include <algorithm>
#include <array>
#include <boost/math/tools/toms748_solve.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "core/errors.hpp"

namespace vibro::twoblock {

template <class System, class State>
class EventLocatingIntegrator {
 public:
  static constexpr std::size_t kGaps = System::kGapCount;

  // eps_abs and eps_rel are odeint's error tolerances; max_dt bounds the step so that a contact
  // shorter than a step (which a sign check at the ends would miss) cannot occur unnoticed at the
  // resolutions we use.
  EventLocatingIntegrator(const System& system, double eps_abs, double eps_rel, double max_dt)
      : system_(system),
        stepper_(boost::numeric::odeint::make_dense_output(
            eps_abs, eps_rel, max_dt, boost::numeric::odeint::runge_kutta_dopri5<State>())),
        max_dt_(max_dt) {}

  // Bounds the work: once steps plus located events exceed `limit`, advance_to throws
  // InputError(`refusal`). Without a call nothing is limited.
  void set_step_limit(std::uint64_t limit, std::string refusal) {
    step_limit_ = limit;
    refusal_ = std::move(refusal);
  }

  void reset(const State& x, double t) {
    stepper_.initialize(x, t, 0.05 * max_dt_);
    cursor_ = t;
    const auto g = system_.gaps(x, t);
    for (std::size_t i = 0; i < kGaps; ++i) closed_[i] = g[i] <= 0.0;
  }

  // Integrates to t_end and returns the time spent with the contact gap closed in [now, t_end].
  double advance_to(double t_end) {
    double closed_time = 0.0;
    for (;;) {
      if (step_count_ + event_count_ > step_limit_) throw InputError(refusal_);
      const double t_hi = std::min(stepper_.current_time(), t_end);
      if (t_hi > cursor_) {
        State x_hi;
        state_at(t_hi, x_hi);
        const auto g_hi = system_.gaps(x_hi, t_hi);
        double t_event = t_hi;
        std::size_t which = kGaps;
        for (std::size_t i = 0; i < kGaps; ++i) {
          if ((g_hi[i] <= 0.0) == closed_[i]) continue;
          const double t_root = locate_crossing(i, t_hi, g_hi[i]);
          if (which == kGaps || t_root < t_event) {
            t_event = t_root;
            which = i;
          }
        }
        if (closed_[System::kContactGap]) closed_time += t_event - cursor_;
        if (which != kGaps) {
          closed_[which] = !closed_[which];
          ++event_count_;
          if (which == System::kContactGap) ++contact_event_count_;
          State x_event;
          state_at(t_event, x_event);
          cursor_ = t_event;
          // Restart from the crossing: the next step starts on the smooth side of the kink.
          stepper_.initialize(x_event, t_event, stepper_.current_time_step());
          continue;
        }
        cursor_ = t_hi;
      }
      if (cursor_ >= t_end) break;
      stepper_.do_step(system_);
      ++step_count_;
    }
    return closed_time;
  }

  // State at the cursor (the last time advance_to reached).
  State state() const {
    State x;
    state_at(cursor_, x);
    return x;
  }
  double time() const { return cursor_; }
  bool contact_closed() const { return closed_[System::kContactGap]; }
  std::uint64_t step_count() const { return step_count_; }
  std::uint64_t event_count() const { return event_count_; }
  // Openings plus closings of the contact gap.
  std::uint64_t contact_event_count() const { return contact_event_count_; }

 private:
  void state_at(double t, State& x) const {
    if (t == stepper_.current_time()) {
      x = stepper_.current_state();
    } else {
      // calc_state is logically const but not declared so in odeint.
      const_cast<Stepper&>(stepper_).calc_state(t, x);
    }
  }

  double gap_at(std::size_t i, double t) const {
    State x;
    state_at(t, x);
    return system_.gaps(x, t)[i];
  }

  // First change of side of gap i in [cursor_, t_hi], on the interpolant.
  double locate_crossing(std::size_t i, double t_hi, double g_hi) const {
    const double g_lo = gap_at(i, cursor_);
    // Right after a restart the gap can sit a rounding error on the old side's far end; the
    // crossing then is at the cursor itself.
    if ((g_lo <= 0.0) != closed_[i]) return cursor_;
    if (g_lo == 0.0) return cursor_;
    std::uintmax_t max_iter = 100;
    const double width_tol = 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, t_hi);
    auto converged = [width_tol](double a, double b) { return std::abs(b - a) <= width_tol; };
    auto gap = [this, i](double t) { return gap_at(i, t); };
    const auto bracket =
        boost::math::tools::toms748_solve(gap, cursor_, t_hi, g_lo, g_hi, converged, max_iter);
    // The side switches at the end of the bracket that lies on the new side.
    const double ga = gap_at(i, bracket.first);
    return ((ga <= 0.0) != closed_[i]) ? bracket.first : bracket.second;
  }

  using Stepper = typename boost::numeric::odeint::result_of::make_dense_output<
      boost::numeric::odeint::runge_kutta_dopri5<State>>::type;

  System system_;
  Stepper stepper_;
  double max_dt_;
  double cursor_ = 0.0;
  std::array<bool, kGaps> closed_{};
  std::uint64_t step_count_ = 0;
  std::uint64_t step_limit_ = std::numeric_limits<std::uint64_t>::max();
  std::string refusal_;
  std::uint64_t event_count_ = 0;
  std::uint64_t contact_event_count_ = 0;
};

}  // namespace vibro::twoblock
