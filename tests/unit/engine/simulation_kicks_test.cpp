// The nve/sphere velocity-Verlet loop: exact for a constant force, rotation untouched without
// torque, and second-order energy error in an elastic collision.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/simulation.hpp"
#include "unit/test_helpers.hpp"

namespace vibro {
namespace {

TEST(Integrator, FreeFallIsExactForConstantForce) {
  SimulationSetup s;
  const Vec3 x0(0.01, -0.02, 0.3), v0(0.1, -0.2, 0.35), w0(30.0, -12.0, 5.0);
  s.particles.add(7, x0, v0, w0, test::kRadius, test::sphere_mass(test::kRadius, test::kDensity));
  // A second grain far away, so the loop's bookkeeping over several grains is exercised.
  s.particles.add(8, Vec3(1, 1, 1), Vec3::Zero(), Vec3::Zero(), 0.001, 1e-5);
  s.gravity = Vec3(0.5, 0.0, -9.81);
  s.dt_s = 1e-5;
  Simulation sim(s);
  sim.setup();
  const int n = 5000;
  for (int k = 1; k <= n; ++k) {
    sim.step();
    if (k % 500 != 0) continue;
    const double t = k * s.dt_s;
    const Vec3 x = x0 + v0 * t + 0.5 * s.gravity * t * t;
    const Vec3 v = v0 + s.gravity * t;
    const auto& p = sim.particles();
    // Verlet is exact for constant force; what remains is the round-off of k additions of
    // dt v (~4e-6 m) to a 0.3 m coordinate: k * eps * 0.3 m < 1e-12 m.
    EXPECT_LE((p.x[0] - x).norm(), 1e-12) << "step " << k;
    // Velocity: k additions of dt g / 2 (~5e-5 m/s) to ~0.4 m/s: k * eps * 0.5 < 1e-12 m/s.
    EXPECT_LE((p.v[0] - v).norm(), 1e-12) << "step " << k;
    // No torque: the spin is untouched bit for bit, and spin does not move the grain.
    EXPECT_EQ(p.omega[0], w0);
    EXPECT_EQ(p.omega[1], Vec3::Zero());
  }
  EXPECT_NEAR(sim.time(), n * s.dt_s, 1e-15);  // t = step * dt, one rounding
}

// Relative energy errors of an elastic head-on collision at dt. The error left after the
// collision depends on where the contact starts relative to the step grid (the Hertz force is
// not smooth at d = 0), so it is taken as the maximum over `phases` start offsets; the maximum
// error during the contact (the shadow-energy oscillation, KE + U_el) is the clean O(dt^2)
// measure.
struct EnergyErrors {
  double during = 0.0, after = 0.0;
};
EnergyErrors elastic_collision_errors(double dt, int phases) {
  EnergyErrors e;
  const double v = 0.1;
  for (int k = 0; k < phases; ++k) {
    // Offsets of the initial gap spanning one step of approach (v dt).
    const double gap = 1e-5 + v * dt * k / phases;
    const test::ImpactResult r = test::run_head_on(v, test::elastic_material(), dt, gap);
    e.during = std::max(e.during, r.max_abs_energy_error / r.ke_before);
    e.after = std::max(e.after, std::fabs(r.ke_after - r.ke_before) / r.ke_before);
  }
  return e;
}

TEST(Integrator, EnergyErrorIsSecondOrderInDt) {
  // The contact at 0.1 m/s lasts ~0.44 ms: dt = 2e-5 gives ~22 steps, the coarsest sane dt.
  const double dt = 2e-5;
  const EnergyErrors e1 = elastic_collision_errors(dt, 8);
  const EnergyErrors e2 = elastic_collision_errors(dt / 2, 8);
  const EnergyErrors e4 = elastic_collision_errors(dt / 4, 8);
  // Second order: each halving divides the error by ~4; [3, 5] allows the step-phase wobble.
  EXPECT_GT(e1.during / e2.during, 3.0) << e1.during << " " << e2.during;
  EXPECT_LT(e1.during / e2.during, 5.0) << e1.during << " " << e2.during;
  EXPECT_GT(e2.during / e4.during, 3.0) << e2.during << " " << e4.during;
  EXPECT_LT(e2.during / e4.during, 5.0) << e2.during << " " << e4.during;
  // After the collision: per-halving ratios wobble with the step phase (measured 15, 1.7), but
  // over two halvings the error must fall at least as fast as dt^2 would make it (16x; 4x
  // required to leave room for the wobble), and stay below the in-contact oscillation.
  EXPECT_GT(e1.after / e4.after, 4.0) << e1.after << " " << e4.after;
  EXPECT_LE(e1.after, e1.during);
  EXPECT_LE(e4.after, e4.during);
  EXPECT_LT(e1.during, 1e-2);  // 22 steps per contact: (pi/22)^2 / 2 ~ 1 % at most
}

}  // namespace
}  // namespace vibro
