#include "twoblock/small_oscillation.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <numbers>

#include "twoblock/event_locating_integrator.hpp"

namespace vibro::twoblock {
namespace {

// State: y, y', and the running integrals of y and y^2.
using ReducedState = std::array<double, 4>;

class ReducedHertzSystem {
 public:
  static constexpr std::size_t kGapCount = 1;
  static constexpr std::size_t kContactGap = 0;
  explicit ReducedHertzSystem(const SmallOscillationCase& c) : c_(c) {}

  void operator()(const ReducedState& s, ReducedState& ds, double t) const {
    const double stretch = 1.0 + s[0];
    const double spring = std::copysign(std::pow(std::abs(stretch), c_.beta), stretch);
    const double drive = c_.amplitude * (c_.omega * c_.omega * std::cos(c_.omega * t) +
                                         c_.gamma * c_.omega * std::sin(c_.omega * t));
    ds[0] = s[1];
    ds[1] = 1.0 - c_.force + drive - spring - c_.gamma * s[1];
    ds[2] = s[0];
    ds[3] = s[0] * s[0];
  }
  std::array<double, kGapCount> gaps(const ReducedState& s, double) const { return {1.0 + s[0]}; }

 private:
  SmallOscillationCase c_;
};

}  // namespace

double small_oscillation_mean(double beta, double force, double psi2) {
  const double lambda = 0.5 * beta * (beta - 1.0);
  const double rhs = -force - lambda * psi2;
  if (lambda == 0.0) return rhs / beta;
  const double disc = beta * beta + 4.0 * lambda * rhs;
  if (disc < 0.0) return std::nan("");  // no small-oscillation steady state
  // The root near zero, written to avoid cancellation.
  return 2.0 * rhs / (beta + std::sqrt(disc));
}

SmallOscillationRow evaluate_small_oscillation(const SmallOscillationCase& c) {
  SmallOscillationRow r;
  r.c = c;
  const double a = c.amplitude, g = c.gamma, w = c.omega;
  r.psi2_seed = 0.5 * w * w * (a * a * w * w + g * g);
  r.psi2_inertial = 0.5 * a * a * (1.0 + g * g / (w * w));
  const std::complex<double> psi =
      a * std::complex<double>(w * w, -g * w) / std::complex<double>(c.beta - w * w, g * w);
  r.psi2_linear = 0.5 * std::norm(psi);
  r.q_seed = small_oscillation_mean(c.beta, c.force, r.psi2_seed);
  r.q_inertial = small_oscillation_mean(c.beta, c.force, r.psi2_inertial);
  r.q_linear = small_oscillation_mean(c.beta, c.force, r.psi2_linear);
  r.q_static = small_oscillation_mean(c.beta, c.force, 0.0);

  // Numerics: start at the static solution, wait out the transient (the slowest decay rate is
  // g/2 or beta/g), then average over whole periods.
  const double period = 2.0 * std::numbers::pi / w;
  const double relax = std::max(2.0 / g, g / c.beta);
  const double t_start = period * std::ceil(20.0 * relax / period + 20.0);
  const double t_window = 200.0 * period;
  EventLocatingIntegrator<ReducedHertzSystem, ReducedState> integrator(ReducedHertzSystem(c), 1e-12,
                                                                       1e-11, period / 40);
  integrator.reset({std::pow(1.0 - c.force, 1.0 / c.beta) - 1.0, 0.0, 0.0, 0.0}, 0.0);
  integrator.advance_to(t_start);
  const ReducedState s0 = integrator.state();
  integrator.advance_to(t_start + t_window);
  const ReducedState s1 = integrator.state();
  r.q_numeric = (s1[2] - s0[2]) / t_window;
  r.psi2_numeric = (s1[3] - s0[3]) / t_window - r.q_numeric * r.q_numeric;
  return r;
}

}  // namespace vibro::twoblock
