#pragma once
// The one-particle model (seed appendix C, first part): a grain in a one-dimensional cage,
// tied by a spring to the base of a box that oscillates as z_p(t) = A cos(2 pi f t), and damped
// by the surrounding (on average resting) grains with a frequency-dependent viscosity:
//   m x'' = -k |x - z_p|^beta sign(x - z_p) - gamma(f) x',     gamma(f) = gamma0 f^alpha.
// x is measured from the spring's rest position. The damping acts on the absolute velocity (the
// cage, not the box, dissipates); this is what gives the kinetic energy an interior maximum in f.
// The observable is the mean kinetic energy K = <m x'^2 / 2> in the steady state. For beta = 1
//   K = m omega^2 |X|^2 / 4,   X = k A / (k - m omega^2 + i gamma omega).
#include <array>
#include <cmath>
#include <numbers>

namespace vibro::twoblock {

struct OneParticleParameters {
  double beta = 1.0;
  double stiffness = 1.0;  // k
  double gamma0 = 1.0;     // viscosity prefactor: gamma = gamma0 f^alpha
  double alpha = 0.67;
  double mass = 1.0;
  double amplitude = 0.01;  // A
  double frequency = 0.1;   // f

  double gamma() const { return gamma0 * std::pow(frequency, alpha); }
  double angular_frequency() const { return 2.0 * std::numbers::pi * frequency; }
  double period() const { return 1.0 / frequency; }
};

// Steady-state mean kinetic energy of the linear (beta = 1) oscillator.
double one_particle_energy_analytic(const OneParticleParameters& p);

struct EnergySettings {
  int transient_periods = 40;  // at least; extended to cover ~10 relaxation times
  int measure_periods = 40;
  double tolerance = 1e-9;
  bool check_convergence = true;
};

struct EnergyResult {
  double energy = 0.0;           // <m x'^2 / 2> over the window
  double drel_duration = -1.0;   // relative change when the window is doubled
  double drel_tolerance = -1.0;  // relative change when the tolerance is halved
  int transient_periods = 0;
};

EnergyResult measure_one_particle_energy(const OneParticleParameters& p, const EnergySettings& s);

}  // namespace vibro::twoblock
