#include "twoblock/one_particle_model.hpp"

#include <algorithm>
#include <complex>

#include "twoblock/event_locating_integrator.hpp"

namespace vibro::twoblock {
namespace {

// State: x, v and the running integral of the kinetic energy (so the average needs no sampling).
using OneParticleState = std::array<double, 3>;

class OneParticleSystem {
 public:
  static constexpr std::size_t kGapCount = 1;
  static constexpr std::size_t kContactGap = 0;

  explicit OneParticleSystem(const OneParticleParameters& p)
      : p_(p), omega_(p.angular_frequency()), gamma_(p.gamma()) {}

  void operator()(const OneParticleState& s, OneParticleState& ds, double t) const {
    const double u = s[0] - p_.amplitude * std::cos(omega_ * t);
    const double spring = p_.beta == 1.0
                              ? p_.stiffness * u
                              : p_.stiffness * std::copysign(std::pow(std::abs(u), p_.beta), u);
    ds[0] = s[1];
    ds[1] = (-spring - gamma_ * s[1]) / p_.mass;
    ds[2] = 0.5 * p_.mass * s[1] * s[1];
  }

  // The spring's extension: for beta = 3/2 the force is not twice differentiable at zero.
  std::array<double, kGapCount> gaps(const OneParticleState& s, double t) const {
    return {s[0] - p_.amplitude * std::cos(omega_ * t)};
  }

 private:
  OneParticleParameters p_;
  double omega_;
  double gamma_;
};

struct EnergyRun {
  double window_energy;
  double doubled_energy;
  int transient;
};

EnergyRun run(const OneParticleParameters& p, const EnergySettings& s, double tolerance) {
  const double period = p.period();
  // Envelope decay time 2m/gamma (underdamped) or gamma/k (overdamped): wait 20 of the longer,
  // so that the transient's share of the energy is ~e^-20.
  const double relax_time = std::max(2.0 * p.mass / p.gamma(), p.gamma() / p.stiffness);
  const int transient =
      std::max(s.transient_periods, static_cast<int>(std::ceil(20.0 * relax_time / period)));
  EventLocatingIntegrator<OneParticleSystem, OneParticleState> integrator(
      OneParticleSystem(p), tolerance * p.amplitude, tolerance, period / 40.0);
  integrator.reset({p.amplitude, 0.0, 0.0}, 0.0);
  integrator.advance_to(transient * period);
  const double w0 = integrator.state()[2];
  integrator.advance_to((transient + s.measure_periods) * period);
  const double w1 = integrator.state()[2];
  double w2 = w1;
  if (s.check_convergence) {
    integrator.advance_to((transient + 2 * s.measure_periods) * period);
    w2 = integrator.state()[2];
  }
  const double window = s.measure_periods * period;
  return {(w1 - w0) / window, (w2 - w0) / (2.0 * window), transient};
}

}  // namespace

double one_particle_energy_analytic(const OneParticleParameters& p) {
  const double w = p.angular_frequency();
  const std::complex<double> x =
      p.stiffness * p.amplitude / std::complex<double>(p.stiffness - p.mass * w * w, p.gamma() * w);
  return 0.25 * p.mass * w * w * std::norm(x);
}

EnergyResult measure_one_particle_energy(const OneParticleParameters& p, const EnergySettings& s) {
  EnergyResult out;
  const EnergyRun base = run(p, s, s.tolerance);
  out.energy = base.window_energy;
  out.transient_periods = base.transient;
  if (s.check_convergence) {
    out.energy = base.doubled_energy;
    out.drel_duration = std::abs(base.doubled_energy / base.window_energy - 1.0);
    const EnergyRun fine = run(p, s, 0.5 * s.tolerance);
    out.drel_tolerance = std::abs(fine.window_energy / base.window_energy - 1.0);
  }
  return out;
}

}  // namespace vibro::twoblock
