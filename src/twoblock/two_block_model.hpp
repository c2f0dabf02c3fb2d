#pragma once
// The two-block model (seed appendix C, shared contract in docs/twoblock.md).
//
// A particle (height z) sits between a bottom plate z_p(t) = A cos(2 pi f t) and a free top plate
// (height z_t). Both masses are m. One-sided springs act only while compressed:
//   bottom spring: compression c1 = max(0, l0 - (z - z_p)),   force +F1 on the particle,
//   top spring:    compression c2 = max(0, l0 - (z_t - z)),   force -F2 on the particle,
//                                                             force +F2 on the top plate.
// Two spring laws (identical for beta = 1), for a spring of length d = l0 - c < l0:
//   kCompression: F = k c^beta                 (docs/model.md, Two-block model; Hertz: beta 3/2)
//   kLength:      F = k (l0^beta - |d|^beta sign(d))   (seed appendix C: the spring term
//                 k |z - z_t|^beta sign(z - z_t) plus the reaction N = k l0^beta; in
//                 y = (d - l0) / l0 it is -k l0^beta (beta y + (3/8) y^2 + ...), the seed's
//                 expansion with lambda = 3/8)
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

enum class SpringLaw { kCompression, kLength };

struct TwoBlockParameters {
  double beta = 1.5;                        // contact exponent: 1 (Hooke) or 1.5 (Hertz)
  SpringLaw law = SpringLaw::kCompression;  // spring force law (see above)
  double k1 = 1.0;                          // bottom spring stiffness (force / length^beta)
  double k2 = 1.0;                          // top spring stiffness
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

// One-sided power-law spring force for a gap = d - l0 (negative gap = compression).
inline double spring_force(double stiffness, double gap, double beta) {
  if (gap >= 0.0) return 0.0;
  const double compression = -gap;
  return beta == 1.0 ? stiffness * compression : stiffness * compression * std::sqrt(compression);
}

// The seed's length law, k (l0^beta - |d|^beta sign(d)) with d = l0 + gap, for gap < 0; written
// with expm1/log1p so that small compressions keep their relative precision. beta = 1 gives the
// compression law exactly, and is computed by it.
inline double length_spring_force(double stiffness, double gap, double beta, double l0) {
  if (gap >= 0.0) return 0.0;
  if (beta == 1.0) return spring_force(stiffness, gap, beta);
  const double scale = stiffness * std::pow(l0, beta);
  const double u = gap / l0;  // in (-1, 0) while the spring length stays positive
  if (u > -1.0) return -scale * std::expm1(beta * std::log1p(u));
  return scale * (1.0 + std::pow(-1.0 - u, beta));
}

inline double spring_force(const TwoBlockParameters& p, double stiffness, double gap) {
  return p.law == SpringLaw::kLength ? length_spring_force(stiffness, gap, p.beta, p.l0)
                                     : spring_force(stiffness, gap, p.beta);
}

// Static compression c (> 0) of a spring carrying the force F.
inline double static_compression(const TwoBlockParameters& p, double stiffness, double force) {
  if (p.law == SpringLaw::kCompression || p.beta == 1.0) {
    return std::pow(force / stiffness, 1.0 / p.beta);
  }
  const double ratio = force / (stiffness * std::pow(p.l0, p.beta));
  if (ratio < 1.0) return -p.l0 * std::expm1(std::log1p(-ratio) / p.beta);
  return p.l0 * (1.0 + std::pow(ratio - 1.0, 1.0 / p.beta));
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
    const double f_bottom = spring_force(p_, p_.k1, s[kParticleX] - zp);
    const double f_top = spring_force(p_, p_.k2, s[kTopX] - s[kParticleX]);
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
  const double c1 = static_compression(p, p.k1, p.force_p);
  const double c2 = static_compression(p, p.k2, p.force_p);
  const double x = p.amplitude - c1;
  return {x, 0.0, x - c2, 0.0};
}

// Length scale of the motion, used to scale the absolute error tolerance. It is homogeneous of
// degree one under (A, F_P) -> (s A, s F_P) for beta = 1.
inline double two_block_length_scale(const TwoBlockParameters& p) {
  return p.amplitude + static_compression(p, p.k2, p.force_p);
}

}  // namespace vibro::twoblock
