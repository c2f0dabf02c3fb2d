// The lid (VerticalSlider): 1-DOF translation along z under its own weight and the members'
// forces; its square lattice of members.
#include "bodies/vertical_slider.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>

#include "engine/simulation.hpp"
#include "unit/test_helpers.hpp"

namespace vibro {
namespace {

constexpr double kR = 0.045;  // the seed's container radius [m]

TEST(VerticalSlider, LatticeCountIsTheClosestToTheSeedsCount) {
  const double rmax = kR - test::kRadius;
  const LidLattice lat = VerticalSlider::square_lattice(rmax, 1773);
  const int count = static_cast<int>(lat.offsets_m.size());
  EXPECT_EQ(count, VerticalSlider::lattice_count(rmax, lat.spacing_m, lat.centred));
  // The documented outcome (docs/rheometer.md): no square lattice has exactly 1773 nodes
  // within 43 mm (the count jumps by 4 to 16 as rings of nodes enter); the closest is 1780 at
  // 1.80986 mm spacing, shifted by half a spacing from the axis.
  EXPECT_EQ(count, 1780);
  EXPECT_FALSE(lat.centred);
  EXPECT_NEAR(lat.spacing_m, 1.80986e-3, 0.00001e-3);
  // No spacing near it gives a closer count, with either centring.
  for (int k = -300; k <= 300; ++k) {
    const double s = lat.spacing_m * (1.0 + 1e-4 * k);
    for (const bool centred : {true, false}) {
      EXPECT_GE(std::abs(VerticalSlider::lattice_count(rmax, s, centred) - 1773), 7);
    }
  }
  // The area estimate pi rmax^2 / s^2 is the count up to the rim's irregularity (~1 %).
  EXPECT_NEAR(std::numbers::pi * rmax * rmax / (lat.spacing_m * lat.spacing_m), count,
              0.01 * count);
  for (const Vec3& o : lat.offsets_m) {
    EXPECT_LE(std::hypot(o.x(), o.y()), rmax * (1.0 + 1e-15));
    EXPECT_EQ(o.z(), 0.0);
  }
}

struct LidRig {
  std::shared_ptr<VerticalSlider> lid;
  std::unique_ptr<Simulation> sim;
  std::vector<Vec3> offsets;
};

LidRig make_rig(double z0, double mass, const Vec3& g) {
  LidRig rig;
  rig.offsets = VerticalSlider::square_lattice(0.01, 50).offsets_m;
  SimulationSetup s;
  std::vector<int> members;
  for (std::size_t k = 0; k < rig.offsets.size(); ++k) {
    members.push_back(static_cast<int>(k));
    s.particles.add(static_cast<std::int64_t>(k) + 1, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                    test::kRadius, mass / static_cast<double>(rig.offsets.size()));
  }
  rig.lid = std::make_shared<VerticalSlider>(members, rig.offsets, z0, mass, g.z());
  s.bodies.push_back(rig.lid);
  s.gravity = g;
  s.dt_s = 1e-5;
  rig.sim = std::make_unique<Simulation>(std::move(s));
  rig.sim->setup();
  return rig;
}

TEST(VerticalSlider, FreeFallFollowsZ0PlusHalfGT2) {
  const double g = -9.81, z0 = 0.05;
  LidRig rig = make_rig(z0, 0.06, Vec3(0.0, 0.0, g));
  const std::int64_t n = 5000;
  rig.sim->run(n);
  const double t = static_cast<double>(n) * rig.sim->dt();
  // Velocity Verlet is exact for a constant force; the tolerances cover round-off of n adds.
  EXPECT_NEAR(rig.lid->z(), z0 + 0.5 * g * t * t, 1e-13);
  EXPECT_NEAR(rig.lid->vz(), g * t, 1e-12 * std::abs(g * t));
  // Kinetic energy gained = work of the weight M g (z - z0).
  EXPECT_NEAR(rig.lid->kinetic_energy(), 0.06 * g * (rig.lid->z() - z0), 1e-12);
  EXPECT_NEAR(rig.lid->external_power(), 0.06 * g * rig.lid->vz(), 1e-15);
}

TEST(VerticalSlider, MembersStayRigidlyPlacedAndMoveOnlyAlongZ) {
  LidRig rig = make_rig(0.05, 0.06, Vec3(0.0, 0.0, -9.81));
  rig.sim->run(3000);
  const ParticleState& p = rig.sim->particles();
  ASSERT_LT(rig.lid->z(), 0.05 - 1e-4);  // it fell, so a member left behind would show
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(p.x[k].x(), rig.offsets[k].x());
    EXPECT_EQ(p.x[k].y(), rig.offsets[k].y());
    EXPECT_EQ(p.x[k].z(), rig.lid->z());
    EXPECT_EQ(p.v[k], Vec3(0.0, 0.0, rig.lid->vz()));
    EXPECT_EQ(p.omega[k], Vec3::Zero());
  }
}

TEST(VerticalSlider, MemberForcesBalanceTheWeight) {
  // Members pushed up with a total M g: the lid stays at rest (one step, by hand).
  const double mass = 0.06, g = -9.81;
  ParticleState p;
  for (int k = 0; k < 4; ++k) p.add(k + 1, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.002, 0.015);
  VerticalSlider lid({0, 1, 2, 3},
                     {Vec3(0.01, 0, 0), Vec3(-0.01, 0, 0), Vec3(0, 0.01, 0), Vec3(0, -0.01, 0)},
                     0.03, mass, g);
  lid.place_members(p, 0.0);
  for (int k = 0; k < 4; ++k) p.f[static_cast<std::size_t>(k)] = Vec3(3.0, 0.0, -mass * g / 4.0);
  lid.setup_forces(p, 0.0);
  EXPECT_NEAR(lid.contact_force_z(), -mass * g, 1e-15);
  lid.initial_integrate(p, 1e-5, 1e-5);
  lid.final_integrate(p, 1e-5, 1e-5);
  EXPECT_NEAR(lid.vz(), 0.0, 1e-18);  // round-off of M g / 4 summed
  EXPECT_NEAR(lid.z(), 0.03, 1e-18);
}

TEST(VerticalSlider, MemberStateIsWhatTheArraysHold) {
  // Threads read a lid member's state from the lid (member_state) instead of the particle
  // arrays: it must be the arrays' bits after each half of a step, the lid falling and pushed.
  const double mass = 0.06, g = -9.81;
  ParticleState p;
  for (int k = 0; k < 4; ++k) p.add(k + 1, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.002, 0.015);
  VerticalSlider lid(
      {0, 1, 2, 3},
      {Vec3(0.0123, 0, 0), Vec3(-0.01, 0.0031, 0), Vec3(0, 0.0107, 0), Vec3(0.0002, -0.01, 0)},
      0.03, mass, g);
  lid.place_members(p, 0.0);
  auto expect_same = [&](const char* when, int step) {
    for (std::size_t k = 0; k < 4; ++k) {
      Vec3 x, v, w;
      ASSERT_TRUE(lid.member_state(k, x, v, w));
      EXPECT_EQ(x, p.x[k]) << when << " step " << step << ", member " << k;
      EXPECT_EQ(v, p.v[k]) << when << " step " << step << ", member " << k;
      EXPECT_EQ(w, p.omega[k]) << when << " step " << step << ", member " << k;
    }
  };
  expect_same("placed", 0);
  for (int step = 1; step <= 50; ++step) {
    for (std::size_t k = 0; k < 4; ++k)
      p.f[k] = Vec3(0.1, -0.2, 0.003 * static_cast<double>(k) + 0.01 * step);
    lid.initial_integrate(p, 1e-5, 1e-5 * step);
    expect_same("after initial_integrate", step);
    lid.final_integrate(p, 1e-5, 1e-5 * step);
    expect_same("after final_integrate", step);
  }
  EXPECT_NE(lid.vz(), 0.0);  // it moved, so a stale z or vz would show
}

}  // namespace
}  // namespace vibro
