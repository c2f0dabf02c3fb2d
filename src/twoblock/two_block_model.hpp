#pragma once
// The two-block model (seed appendix C, shared contract in docs/twoblock.md).
//
// A particle (height z) sits between a bottom plate z_p(t) = A cos(2 pi f t) and a free top plate
// (height z_t). Both masses are m. One-sided springs act only while compressed:
//   bottom spring: compression c1 = max(0, l0 - (z - z_p)),   force +k1 c1^beta on the particle,
//   top spring:    compression c2 = max(0, l0 - (z_t - z)),   force -k2 c2^beta on the particle,
//                                                             force +k2 c2^beta on the top plate.
// The particle feels a viscous force -gamma (z' - z_p'); the top plate a constant force -F_P.
//   m z''   = k1 c1^beta - k2 c2^beta - gamma (z' - z_p')
//   m z_t'' = k2 c2^beta - F_P
// The state is stored as displacements from the touching configuration, x = z - l0 and
// x_t = z_t - 2 l0, so that every component is proportional to the amplitude scale. For beta = 1
// the equations are then homogeneous of degree one in (x, x_t, A, F_P), which is what makes the
// invariance (A, F_P) -> (s A, s F_P) exact, provided the error tolerances scale the same way.
#include <array>
#include <cmath>
#include <numbers>

namespace vibro::twoblock {

struct TwoBlockParameters {
  double beta = 1.5;         // contact exponent: 1 (Hooke) or 1.5 (Hertz)
  double k1 = 1.0;           // bottom spring stiffness (force / length^beta)
  double k2 = 1.0;           // top spring stiffness
  double gamma = 5.0;        // viscous coefficient of the particle, relative to the bottom plate
  double l0 = 1.0;           // rest length of both springs
  double mass = 1.0;         // mass of the particle and of the top plate
  double amplitude = 0.037;  // A, bottom plate amplitude (length)
  double force_p = 0.0123;   // F_P, constant downward force on the top plate
  double frequency = 0.3;    // f, drive frequency (cycles per unit time)

  double angular_frequency() const { return 2.0 * std::numbers::pi * frequency; }
  double period() const { return 1.0 / frequency; }
  // Gamma = A f^2 / F_P, the seed's (dimensionful) reduced acceleration.
  double reduced_acceleration() const { return amplitude * frequency * frequency / force_p; }
};

// Indices into the state vector.
enum TwoBlockIndex : std::size_t { kParticleX = 0, kParticleV = 1, kTopX = 2, kTopV = 3 };
using TwoBlockState = std::array<double, 4>;

// One-sided power-law spring force for a gap (negative gap = compression).
inline double spring_force(double stiffness, double gap, double beta) {
  if (gap >= 0.0) return 0.0;
  const double compression = -gap;
  return beta == 1.0 ? stiffness * compression : stiffness * compression * std::sqrt(compression);
}

// Right-hand side and contact gaps, in the form the event-locating integrator expects.
class TwoBlockSystem {
 public:
  static constexpr std::size_t kGapCount = 2;
  static constexpr std::size_t kContactGap = 1;  // the top contact defines <mu>

  explicit TwoBlockSystem(const TwoBlockParameters& p)
      : p_(p), omega_(p.angular_frequency()), inv_mass_(1.0 / p.mass) {}

  double plate_position(double t) const { return p_.amplitude * std::cos(omega_ * t); }
  double plate_velocity(double t) const { return -p_.amplitude * omega_ * std::sin(omega_ * t); }

  void operator()(const TwoBlockState& s, TwoBlockState& ds, double t) const {
    const double phase = omega_ * t;
    const double zp = p_.amplitude * std::cos(phase);
    const double vp = -p_.amplitude * omega_ * std::sin(phase);
    const double f_bottom = spring_force(p_.k1, s[kParticleX] - zp, p_.beta);
    const double f_top = spring_force(p_.k2, s[kTopX] - s[kParticleX], p_.beta);
    ds[kParticleX] = s[kParticleV];
    ds[kParticleV] = (f_bottom - f_top - p_.gamma * (s[kParticleV] - vp)) * inv_mass_;
    ds[kTopX] = s[kTopV];
    ds[kTopV] = (f_top - p_.force_p) * inv_mass_;
  }

  // Gap 0: particle to bottom plate; gap 1: top plate to particle. Zero crossings are where the
  // right-hand side loses smoothness, so the integrator restarts there.
  std::array<double, kGapCount> gaps(const TwoBlockState& s, double t) const {
    return {s[kParticleX] - plate_position(t), s[kTopX] - s[kParticleX]};
  }

  const TwoBlockParameters& parameters() const { return p_; }

 private:
  TwoBlockParameters p_;
  double omega_;
  double inv_mass_;
};

// Static equilibrium under F_P with the plate at its t = 0 position: both springs carry F_P.
inline TwoBlockState two_block_rest_state(const TwoBlockParameters& p) {
  const double c1 = std::pow(p.force_p / p.k1, 1.0 / p.beta);
  const double c2 = std::pow(p.force_p / p.k2, 1.0 / p.beta);
  const double x = p.amplitude - c1;
  return {x, 0.0, x - c2, 0.0};
}

// Length scale of the motion, used to scale the absolute error tolerance. It is homogeneous of
// degree one under (A, F_P) -> (s A, s F_P) for beta = 1.
inline double two_block_length_scale(const TwoBlockParameters& p) {
  return p.amplitude + std::pow(p.force_p / p.k2, 1.0 / p.beta);
}

}  // namespace vibro::twoblock
