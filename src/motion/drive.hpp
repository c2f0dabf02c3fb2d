#pragma once
// The prescribed vertical motion of the moving walls:
//   dz(t) = offset + A sin(2 pi f t + phase),
// with the wall velocity either the analytic derivative or, to reproduce a LAMMPS moving region,
// the backward difference (dz(t) - dz(t - dt)) / dt (zero at t = 0, as LAMMPS sets it).
// phase = -pi/2 and offset = A give LAMMPS `wiggle`'s A (1 - cos(2 pi f t)).
#include <cmath>
#include <numbers>

namespace vibro::inline motion {

enum class WallVelocity { kAnalytic, kBackwardDifference };

struct Drive {
  double amplitude_m = 0.0;
  double frequency_hz = 0.0;
  double phase_rad = 0.0;
  double offset_m = 0.0;
  WallVelocity velocity = WallVelocity::kAnalytic;

  double angular_frequency() const { return 2.0 * std::numbers::pi * frequency_hz; }

  double displacement(double t_s) const {
    return offset_m + amplitude_m * std::sin(angular_frequency() * t_s + phase_rad);
  }

  double velocity_at(double t_s, double dt_s) const {
    if (velocity == WallVelocity::kBackwardDifference) {
      if (t_s <= 0.0) return 0.0;
      return (displacement(t_s) - displacement(t_s - dt_s)) / dt_s;
    }
    const double w = angular_frequency();
    return amplitude_m * w * std::cos(w * t_s + phase_rad);
  }

  // Rescaled peak acceleration Gamma = (2 pi f)^2 A / g.
  double gamma(double g) const {
    const double w = angular_frequency();
    return w * w * amplitude_m / g;
  }
};

}  // namespace vibro::motion
