// The vane (AxisRotor): 1-DOF rotation about a fixed vertical axis, alone and inside the engine.
#include "bodies/axis_rotor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "engine/simulation.hpp"
#include "unit/test_helpers.hpp"

namespace vibro {
namespace {

constexpr double kSpacing = 1.5 * test::kRadius;  // the seed's vane: overlap by half a radius

// A seed-like vane (10 x 4) as the only particles of a Simulation: no grains, no walls.
struct VaneRig {
  std::shared_ptr<AxisRotor> vane;
  std::unique_ptr<Simulation> sim;
};

VaneRig make_rig(double torque, const Vec3& gravity) {
  SimulationSetup s;
  const double m = test::sphere_mass(test::kRadius, test::kDensity);
  const auto offsets = AxisRotor::blade_offsets(10, 4, kSpacing);
  std::vector<int> members;
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    members.push_back(static_cast<int>(k));
    s.particles.add(static_cast<std::int64_t>(k) + 1, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                    test::kRadius, m);
  }
  VaneRig rig;
  rig.vane =
      std::make_shared<AxisRotor>(members, offsets, Vec3(0.0, 0.0, 0.02), m, test::kRadius, torque);
  s.bodies.push_back(rig.vane);
  s.gravity = gravity;
  s.dt_s = 1e-5;
  rig.sim = std::make_unique<Simulation>(std::move(s));
  rig.sim->setup();
  return rig;
}

TEST(AxisRotor, MomentOfInertiaIsSumOfMemberTerms) {
  const double m = test::sphere_mass(test::kRadius, test::kDensity);
  const auto offsets = AxisRotor::blade_offsets(10, 4, kSpacing);
  ASSERT_EQ(offsets.size(), 40u);
  std::vector<int> members(40);
  for (int k = 0; k < 40; ++k) members[static_cast<std::size_t>(k)] = k;
  AxisRotor vane(members, offsets, Vec3::Zero(), m, test::kRadius, 0.0);
  // Written out: 4 rows of 10 spheres at x = (i - 4.5) s, each m x^2 + 0.4 m r^2.
  double expected = 0.0;
  for (int row = 0; row < 4; ++row) {
    for (int i = 0; i < 10; ++i) {
      const double x = (i - 4.5) * kSpacing;
      expected += m * x * x + 0.4 * m * test::kRadius * test::kRadius;
    }
  }
  EXPECT_NEAR(vane.moment_of_inertia(), expected, 1e-14 * expected);  // round-off only
  EXPECT_NEAR(vane.body_mass(), 40 * m, 1e-14 * 40 * m);
  // The blade is centred: its ends at +-4.5 s in x, its rows at +-1.5 s in z.
  EXPECT_NEAR(offsets.front().x(), -4.5 * kSpacing, 1e-15);
  EXPECT_NEAR(offsets.back().z(), 1.5 * kSpacing, 1e-15);
}

TEST(AxisRotor, ConstantTorqueAloneGivesOmegaEqualTorqueTimesTimeOverInertia) {
  const double torque = 0.006;  // the seed's T [N m]
  // Gravity on: the members must feel none (the axis holds the vane).
  VaneRig rig = make_rig(torque, Vec3(0.0, 0.0, -9.81));
  const std::int64_t n = 2000;
  rig.sim->run(n);
  const double t = static_cast<double>(n) * rig.sim->dt();
  const double inertia = rig.vane->moment_of_inertia();
  const double omega = torque * t / inertia;
  // Velocity Verlet is exact for a constant torque: only round-off (2000 adds) remains.
  EXPECT_NEAR(rig.vane->angular_velocity(), omega, 1e-12 * omega);
  EXPECT_NEAR(rig.vane->angle(), 0.5 * torque * t * t / inertia, 1e-11 * omega * t);
  // The torque's work T theta is the kinetic energy gained; the trapezoid of T Omega is exact.
  EXPECT_NEAR(rig.vane->external_power(), torque * rig.vane->angular_velocity(), 1e-18);
  EXPECT_NEAR(rig.vane->kinetic_energy(), torque * rig.vane->angle(), 1e-10 * torque * omega * t);
}

TEST(AxisRotor, MembersStayRigidlyPlacedAndMoveWithTheBlade) {
  VaneRig rig = make_rig(0.006, Vec3::Zero());
  const ParticleState before = rig.sim->particles();
  rig.sim->run(3000);
  const ParticleState& p = rig.sim->particles();
  const double theta = rig.vane->angle();
  const double omega = rig.vane->angular_velocity();
  ASSERT_GT(theta, 0.1);  // turned noticeably, so a wrong placement would show
  const double c = std::cos(theta), s = std::sin(theta);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 d0 = before.x[i] - Vec3(0.0, 0.0, 0.02);
    const Vec3 want =
        Vec3(0.0, 0.0, 0.02) + Vec3(c * d0.x() - s * d0.y(), s * d0.x() + c * d0.y(), d0.z());
    EXPECT_LT((p.x[i] - want).norm(), 1e-15) << "member " << i;
    const Vec3 d = p.x[i] - Vec3(0.0, 0.0, 0.02);
    const Vec3 v_rigid(-omega * d.y(), omega * d.x(), 0.0);
    EXPECT_LT((p.v[i] - v_rigid).norm(), 1e-15) << "member " << i;
    EXPECT_EQ(p.omega[i], Vec3(0.0, 0.0, omega));
  }
  // Distances between members are those of the blade (rigid).
  for (std::size_t i = 1; i < p.size(); ++i) {
    EXPECT_NEAR((p.x[i] - p.x[0]).norm(), (before.x[i] - before.x[0]).norm(), 1e-15);
  }
}

TEST(AxisRotor, ContactTorqueIsLeverTimesForcePlusMemberTorque) {
  const double m = test::sphere_mass(test::kRadius, test::kDensity);
  ParticleState p;
  p.add(1, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), test::kRadius, m);
  p.add(2, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), test::kRadius, m);
  AxisRotor vane({0, 1}, {Vec3(0.01, 0.0, 0.0), Vec3(-0.01, 0.0, 0.0)}, Vec3(0.0, 0.0, 0.05), m,
                 test::kRadius, 0.0);
  vane.place_members(p, 0.0);
  p.f[0] = Vec3(5.0, 2.0, 7.0);   // (d x F)_z = 0.01 * 2
  p.f[1] = Vec3(0.0, 3.0, -1.0);  // (d x F)_z = -0.01 * 3
  p.torque[1] = Vec3(1.0, 1.0, 0.004);
  vane.setup_forces(p, 0.0);
  EXPECT_NEAR(vane.contact_torque(), 0.01 * 2.0 - 0.01 * 3.0 + 0.004, 1e-17);
  // A locked vane does not respond to it.
  vane.set_locked(true);
  vane.initial_integrate(p, 1e-5, 1e-5);
  vane.final_integrate(p, 1e-5, 1e-5);
  EXPECT_EQ(vane.angular_velocity(), 0.0);
  EXPECT_EQ(vane.angle(), 0.0);
}

}  // namespace
}  // namespace vibro
