// The energy ledger in a small shaken box: the discrete work identity closes to round-off,
// gravity's work matches the potential to O(dt^2) (the exact remainder is known), a system
// without damping or friction dissipates nothing beyond the integrator's O(dt^2) error, and
// damping dissipates monotonically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/simulation.hpp"
#include "unit/test_helpers.hpp"

namespace vibro {
namespace {

constexpr double kBoxRadius = 0.012;  // cylinder radius [m]

// ~150 grains on a loose lattice just above the floor of a cylinder, with random velocities.
// `gamma` > 0 shakes floor and cylinder at 50 Hz with that Gamma.
SimulationSetup shaken_box(const Material& mat, double gamma, double dt, double speed) {
  SimulationSetup s;
  const double r = test::kRadius, m = test::sphere_mass(r, test::kDensity);
  const double spacing = 2.1 * r;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int id = 1;
  for (int iz = 0; iz < 7; ++iz) {
    for (int iy = -2; iy <= 2; ++iy) {
      for (int ix = -2; ix <= 2; ++ix) {
        const Vec3 x(ix * spacing, iy * spacing, r + 1e-4 + iz * spacing);
        if (std::hypot(x.x(), x.y()) > kBoxRadius - r - 1e-4) continue;
        const Vec3 v = speed * Vec3(u(rng), u(rng), u(rng));
        const Vec3 w = speed / r * Vec3(u(rng), u(rng), u(rng));
        s.particles.add(id++, x, v, w, r, m);
      }
    }
  }
  const bool moving = gamma > 0.0;
  s.walls.push_back(test::make_wall(Plane{Vec3::Zero(), Vec3::UnitZ()}, "floor", moving));
  s.walls.push_back(test::make_wall(Cylinder{kBoxRadius}, "cylinder", moving));
  s.material = mat;
  s.dt_s = dt;
  if (moving) {
    s.drive.frequency_hz = 50.0;
    const double w = s.drive.angular_frequency();
    s.drive.amplitude_m = gamma * 9.81 / (w * w);
  }
  return s;
}

double kinetic(const Simulation& sim) {
  return sim.kinetic_energy_translational() + sim.kinetic_energy_rotational();
}

TEST(EnergyLedger, WorkIdentityClosesToRoundOffInShakenBox) {
  Simulation sim(shaken_box(Material{}, 2.0, 1e-5, 0.05));
  ASSERT_GE(sim.particles().size(), 100u);
  EXPECT_NEAR(sim.drive().gamma(9.81), 2.0, 1e-12);
  sim.setup();
  const double u0 = sim.gravitational_energy();
  std::vector<Vec3> f0 = sim.particles().f;
  double worst = 0.0;
  for (int chunk = 0; chunk < 40; ++chunk) {
    sim.run(100);
    const EnergyLedger& L = sim.ledger();
    const double dke = kinetic(sim) - L.kinetic_initial;
    const double works = L.work_gravity + L.work_pair + L.work_wall_contact;
    const double scale = std::fabs(L.work_gravity) + std::fabs(L.work_pair) +
                         std::fabs(L.work_wall_contact) + L.kinetic_initial;
    worst = std::max(worst, std::fabs(dke - works) / scale);
  }
  // Exact discrete identity; what remains is round-off summed over 4000 steps x 150 grains.
  EXPECT_LT(worst, 1e-12);
  const EnergyLedger& L = sim.ledger();
  EXPECT_GT(sim.contact_count() + sim.wall_contact_count(), 50) << "the bed must be in contact";
  EXPECT_GT(L.work_walls_injected, 0.0) << "shaking at Gamma = 2 injects energy";
  EXPECT_GT(sim.dissipated_energy(), 0.0);

  // Gravity: W_g = -dU + dt^2/4 sum_i g . (F_i(end) - F_i(0)) exactly (velocity Verlet's
  // kick-drift algebra), so W_g = -dU to O(dt^2).
  const double du = sim.gravitational_energy() - u0;
  const Vec3 g(0, 0, -9.81);
  double remainder = 0.0;
  for (std::size_t i = 0; i < f0.size(); ++i) {
    remainder += 0.25 * sim.dt() * sim.dt() * g.dot(sim.particles().f[i] - f0[i]);
  }
  // Round-off of U (~6e-3 J, 4000 drifts of cm-scale positions): 1e-9 of it is ample.
  EXPECT_NEAR(L.work_gravity, -du + remainder, 1e-9 * std::fabs(u0));
  // And the remainder is small: O(dt^2) relative to the potential change.
  EXPECT_LT(std::fabs(L.work_gravity + du), 1e-3 * std::fabs(du));
  EXPECT_GT(std::fabs(du), 1e-6) << "the bed must move for this to test anything";
}

// Largest |dissipated energy| over a run, relative to the energy scale (initial kinetic energy
// plus the largest potential-energy change).
double max_relative_dissipation(const Material& mat, double dt, int steps) {
  Simulation sim(shaken_box(mat, 0.0, dt, 0.1));
  sim.setup();
  const double u0 = sim.gravitational_energy();
  double worst = 0.0, scale = kinetic(sim);
  for (int k = 0; k < steps; ++k) {
    sim.step();
    scale = std::max(scale, kinetic(sim) + std::fabs(sim.gravitational_energy() - u0));
    worst = std::max(worst, std::fabs(sim.dissipated_energy()));
  }
  return worst / scale;
}

TEST(EnergyLedger, NoDissipationWithoutDampingOrFriction) {
  const Material elastic = test::elastic_material();
  const double d1 = max_relative_dissipation(elastic, 1e-5, 3000);
  const double d2 = max_relative_dissipation(elastic, 0.5e-5, 6000);
  // Only Verlet's energy error remains: ~(dt/t_c)^2 ~ 5e-4 of the colliding pairs' energy.
  EXPECT_LT(d1, 2e-3);
  // ...and it is O(dt^2): halving dt divides it by ~4 (chaotic many-body runs: > 2.5).
  EXPECT_GT(d1 / d2, 2.5);
}

TEST(EnergyLedger, DampingDissipatesMonotonically) {
  Simulation sim(shaken_box(Material{}, 0.0, 1e-5, 0.1));
  sim.setup();
  const double e0 = kinetic(sim);
  double prev = sim.dissipated_energy();
  double worst_drop = 0.0;
  for (int k = 0; k < 4000; ++k) {
    sim.step();
    const double d = sim.dissipated_energy();
    worst_drop = std::max(worst_drop, prev - d);
    prev = d;
  }
  EXPECT_GT(prev, 0.1 * e0) << "collisions at 0.1 m/s with e ~ 0.6 dissipate a good part";
  EXPECT_LT(worst_drop, 1e-12 * e0);
}

}  // namespace
}  // namespace vibro
