// The plate lid (PlateLid): a massive horizontal plane facing down, free along z, carried by
// the engine as a wall. Checked against analytic motion (free fall, rest on a grain, an
// undamped impact), against the wall contact law evaluated by hand with the plate's position
// and velocity, and for the energy ledger and checkpoints.
#include "bodies/plate_lid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "contact/hertz_history.hpp"
#include "unit/test_helpers.hpp"

namespace vibro {
namespace {

constexpr double kPlateMass = 0.0597;  // the seed's lid: 92 Pa x pi (45 mm)^2 / 9.81 m/s^2

struct PlateRig {
  std::shared_ptr<PlateLid> plate;
  std::unique_ptr<Simulation> sim;
};

// One grain (radius r, steel) at `grain_z` with velocity `grain_vz`, the plate's underside at
// `plate_z` moving at `plate_vz`; an optional floor plane at z = 0 facing up.
PlateRig make_rig(double grain_z, double grain_vz, double plate_z, double plate_vz, const Vec3& g,
                  const Material& mat, bool floor) {
  PlateRig rig;
  SimulationSetup s;
  s.particles.add(1, Vec3(0.0, 0.0, grain_z), Vec3(0.0, 0.0, grain_vz), Vec3::Zero(), test::kRadius,
                  test::sphere_mass(test::kRadius, test::kDensity));
  if (floor) s.walls.push_back(test::make_wall(Plane{Vec3::Zero(), Vec3(0, 0, 1)}, "floor"));
  rig.plate = std::make_shared<PlateLid>(plate_z, kPlateMass, g.z());
  rig.plate->set_state(plate_z, plate_vz);
  s.bodies.push_back(rig.plate);
  s.gravity = g;
  s.material = mat;
  s.dt_s = 1e-5;
  rig.sim = std::make_unique<Simulation>(std::move(s));
  rig.sim->setup();
  return rig;
}

TEST(PlateLid, FreeFallFollowsZ0PlusHalfGT2) {
  // The grain far below and at rest on nothing: it falls too, but never reaches the plate.
  const double g = -9.81, z0 = 0.05;
  PlateRig rig = make_rig(-1.0, 0.0, z0, 0.0, Vec3(0, 0, g), Material{}, false);
  const std::int64_t n = 5000;
  rig.sim->run(n);
  const double t = static_cast<double>(n) * rig.sim->dt();
  // Velocity Verlet is exact for a constant force; the tolerances cover round-off of n adds.
  EXPECT_NEAR(rig.plate->z(), z0 + 0.5 * g * t * t, 1e-13);
  EXPECT_NEAR(rig.plate->vz(), g * t, 1e-12 * std::abs(g * t));
  EXPECT_EQ(rig.plate->contact_force_z(), 0.0);
  // The plate's energies are in the engine's totals (it has no member particles).
  const double m = rig.sim->particles().mass[0];
  const double vg = rig.sim->particles().v[0].z();
  EXPECT_NEAR(rig.sim->kinetic_energy_translational(),
              0.5 * m * vg * vg + 0.5 * kPlateMass * rig.plate->vz() * rig.plate->vz(), 1e-15);
  EXPECT_NEAR(rig.sim->gravitational_energy(),
              -m * g * rig.sim->particles().x[0].z() - kPlateMass * g * rig.plate->z(), 1e-15);
}

TEST(PlateLid, RestingOnAGrainItFeelsItsWeight) {
  // A grain on the floor, the plate dropped on it from just above. The plate rides on the two
  // Hertz contacts in series (k ~ 1.2e4 N/m at the weight, omega ~ 450 rad/s) whose dashpots
  // (m* = the grain's mass, c ~ 1 N s/m in series) give a damping ratio ~0.02: the motion
  // decays like exp(-9 t / s), measured 2e-8 m/s left after 1.5 s. After 5 s it is ~e^-45 of
  // the initial ~1 N swing, below round-off, so 1e-9 relative bounds only round-off, far
  // below any wrong load (a wrong mass or a missing reaction would show at O(1)).
  const double g = -9.81;
  const double r = test::kRadius;
  PlateRig rig = make_rig(r, 0.0, 2.0 * r + 1e-6, 0.0, Vec3(0, 0, g), Material{}, true);
  rig.sim->run(500000);
  const double weight = -kPlateMass * g;
  EXPECT_NEAR(rig.plate->contact_force_z(), weight, 1e-9 * weight);
  EXPECT_NEAR(rig.plate->vz(), 0.0, 1e-9);
  // The grain is squeezed by the plate's weight: its overlap with the plate is the Hertz
  // overlap for M g, d = (M g / (kn sqrt(r)))^(2/3) (R* = r for a flat wall).
  const Material mat;
  const double d = std::pow(weight / (mat.kn * std::sqrt(r)), 2.0 / 3.0);
  const double gap = rig.plate->z() - rig.sim->particles().x[0].z();
  EXPECT_NEAR(r - gap, d, 1e-9 * d);
  // The grain is in equilibrium: the floor carries grain and plate.
  EXPECT_EQ(rig.sim->wall_contact_count(), 2);
  EXPECT_NEAR(rig.sim->particles().f[0].z(), 0.0, 1e-9 * weight);
}

TEST(PlateLid, ContactIsTheWallLawWithThePlatesPositionAndVelocity) {
  // No gravity: the plate comes down at 0.2 m/s onto a free grain. Before each step the
  // expected state at the force evaluation is built by hand (half kick and drift of grain and
  // plate, exactly as velocity Verlet does), the wall contact law is evaluated for a plane at
  // the plate's height with the plate's velocity as wall velocity, and the engine's grain
  // force and plate reaction must agree. Same operations in the same order, so the
  // tolerances are a few ulps of the force (1e-12 relative).
  const double r = test::kRadius;
  const Material mat;  // damped and frictional
  // The grain has a sideways velocity and spin so that the tangential history is exercised.
  PlateRig rig = make_rig(0.0, 0.0, r + 1e-5, -0.2, Vec3::Zero(), mat, false);
  ParticleState& p = rig.sim->mutable_particles();
  p.v[0] = Vec3(0.03, -0.01, 0.0);
  p.omega[0] = Vec3(5.0, 2.0, -1.0);
  rig.sim->setup();
  const double dt = rig.sim->dt();
  const double m = p.mass[0];
  Vec3 shear = Vec3::Zero();
  int touching_steps = 0;
  for (int step = 0; step < 3000; ++step) {
    const Vec3 vh = p.v[0] + (0.5 * dt / m) * p.f[0];
    const Vec3 wh = p.omega[0] + (0.5 * dt / (kSphereInertiaFactor * m * r * r)) * p.torque[0];
    const Vec3 x = p.x[0] + dt * vh;
    const double vzh =
        rig.plate->vz() + 0.5 * dt * (rig.plate->contact_force_z() + 0.0) / kPlateMass;
    const double z = rig.plate->z() + dt * vzh;
    rig.sim->step();
    ASSERT_EQ(rig.plate->z(), z) << "step " << step;
    const double dist = z - x.z();  // grain below the plane, normal -z
    if (dist >= r) {
      EXPECT_EQ(p.f[0], Vec3::Zero());
      shear.setZero();
      continue;
    }
    ++touching_steps;
    ContactKinematics c;
    c.delta = Vec3(0.0, 0.0, -dist);
    c.rsq = dist * dist;
    c.contact_distance = r;
    c.reduced_radius = r;  // flat wall
    c.reduced_mass = m;    // LAMMPS wall/gran: the grain's mass
    c.relative_velocity = vh - Vec3(0.0, 0.0, vzh);
    c.spin_sum = r * wh;
    const ContactForce want = hertz_history(mat, c, dt, true, shear);
    const double scale = want.force.norm();
    EXPECT_LE((p.f[0] - want.force).norm(), 1e-12 * scale) << "step " << step;
    EXPECT_LE((p.torque[0] + r * want.n_cross_ft).norm(), 1e-12 * r * scale) << "step " << step;
    // The plate feels the grain's reaction along z only.
    EXPECT_NEAR(rig.plate->contact_force_z(), -p.f[0].z(), 1e-15 * scale) << "step " << step;
  }
  // The 20 um approach at 0.2 m/s takes 10 steps; the contact lasts ~100 steps, all checked.
  EXPECT_GT(touching_steps, 50);
  EXPECT_LT(touching_steps, 2990);  // and it ended: the grain was knocked away
}

TEST(PlateLid, UndampedImpactConservesMomentumAndEnergy) {
  // No dissipation, no gravity: the plate (M) hits a grain (m) at rest at u = 0.2 m/s. Two-body
  // Hertz impact with reduced mass mu = m M / (m + M): maximal overlap
  // d_max = (5 mu u^2 / (4 kn sqrt(r)))^(2/5), elastic rebound, momentum M u conserved.
  const double r = test::kRadius, u = 0.2;
  PlateRig rig = make_rig(0.0, 0.0, r + 1e-6, -u, Vec3::Zero(), test::elastic_material(), false);
  const ParticleState& p = rig.sim->particles();
  const double m = p.mass[0];
  const double mu = m * kPlateMass / (m + kPlateMass);
  const double kn = test::elastic_material().kn;
  const double d_max = std::pow(5.0 * mu * u * u / (4.0 * kn * std::sqrt(r)), 0.4);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    rig.sim->step();
    worst = std::max(worst, r - (rig.plate->z() - p.x[0].z()));
  }
  ASSERT_EQ(rig.sim->wall_contact_count(), 0);  // separated again
  // ~100 steps per contact: the sampled maximum and the trapezoid energy are O(dt^2) off,
  // 1e-3 relative bounds both (the undamped two-grain impact test measures ~1e-4).
  EXPECT_NEAR(worst, d_max, 1e-3 * d_max);
  const double p_total = m * p.v[0].z() + kPlateMass * rig.plate->vz();
  EXPECT_NEAR(p_total, -kPlateMass * u, 1e-12 * kPlateMass * u);  // exact pairwise reaction
  // Elastic rebound: the relative velocity is reversed (the grain below now moves away
  // downwards faster than the plate).
  EXPECT_NEAR(p.v[0].z() - rig.plate->vz(), -u, 1e-3 * u);
  // Energy: the ledger closes to round-off and the contact dissipated nothing (O(dt^2)).
  const double ke0 = 0.5 * kPlateMass * u * u;
  const double ke = rig.sim->kinetic_energy_translational() + rig.sim->kinetic_energy_rotational();
  const EnergyLedger& L = rig.sim->ledger();
  EXPECT_NEAR(ke - L.kinetic_initial, L.kinetic_change_from_works(), 1e-13 * ke0);
  EXPECT_NEAR(L.kinetic_initial, ke0, 1e-15 * ke0);
  EXPECT_NEAR(ke, ke0, 1e-3 * ke0);
  EXPECT_NEAR(rig.sim->dissipated_energy(), 0.0, 1e-3 * ke0);
}

TEST(PlateLid, DampedBounceLedgerClosesAndDissipates) {
  // Gravity, damping, friction, a floor: the plate dropped on a grain bounces and settles.
  // The ledger's exact identity holds to round-off; the energy lost is positive and equals
  // the drop in total mechanical energy (no drive: nothing is injected).
  const double r = test::kRadius, g = -9.81;
  PlateRig rig = make_rig(r, 0.0, 2.0 * r + 2e-4, 0.0, Vec3(0, 0, g), Material{}, true);
  rig.sim->mutable_particles().v[0] = Vec3(0.02, 0.0, 0.0);  // slides: friction works
  rig.sim->setup();
  auto mech = [&] {
    return rig.sim->kinetic_energy_translational() + rig.sim->kinetic_energy_rotational() +
           rig.sim->gravitational_energy() + rig.sim->elastic_energy();
  };
  const double e0 = mech();
  rig.sim->run(20000);
  const EnergyLedger& L = rig.sim->ledger();
  const double ke = rig.sim->kinetic_energy_translational() + rig.sim->kinetic_energy_rotational();
  const double scale = std::abs(L.work_gravity) + std::abs(L.work_wall_contact) +
                       std::abs(L.work_body_contacts) + std::abs(L.work_body_external);
  EXPECT_NEAR(ke - L.kinetic_initial, L.kinetic_change_from_works(), 1e-13 * scale);
  const double lost = e0 - mech();
  EXPECT_GT(rig.sim->dissipated_energy(), 0.0);
  // The works of gravity equal minus the potential change up to an O(dt^2) boundary term
  // (README, energy ledger), ~1e-8 of the 1e-4 J drop here; 1e-4 relative covers it.
  EXPECT_NEAR(rig.sim->dissipated_energy(), lost, 1e-4 * std::abs(lost));
  EXPECT_EQ(L.work_walls_injected, 0.0);  // the plate is not a driven wall
}

TEST(PlateLid, CheckpointRestartIsBitwise) {
  // A grain bouncing between floor and plate, lists rebuilt as the plate falls; restart at
  // step 700 of 1500 must give the same bits (the plate's list reference is in its state).
  const double r = test::kRadius, g = -9.81;
  auto build = [&] {
    return make_rig(r, 0.0, 2.0 * r + 3e-3, -0.3, Vec3(0, 0, g), Material{}, true);
  };
  PlateRig straight = build();
  straight.sim->run(1500);
  PlateRig first = build();
  first.sim->run(700);
  const CheckpointState state = first.sim->save_checkpoint();
  PlateRig resumed = build();
  resumed.sim->restore_checkpoint(state);
  resumed.sim->run(800);
  EXPECT_GT(straight.sim->neighbor_builds(), 2);  // the plate's 3 mm fall forced rebuilds
  EXPECT_EQ(straight.plate->z(), resumed.plate->z());
  EXPECT_EQ(straight.plate->vz(), resumed.plate->vz());
  EXPECT_EQ(straight.plate->contact_force_z(), resumed.plate->contact_force_z());
  EXPECT_EQ(straight.sim->particles().x[0], resumed.sim->particles().x[0]);
  EXPECT_EQ(straight.sim->particles().v[0], resumed.sim->particles().v[0]);
  EXPECT_EQ(straight.sim->ledger().work_body_contacts, resumed.sim->ledger().work_body_contacts);
}

}  // namespace
}  // namespace vibro
