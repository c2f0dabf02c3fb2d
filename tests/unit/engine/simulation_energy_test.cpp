// The wall power on the grains, sum F_wall . v_grain (the seed's w_d times N), against the
// drive's input sum F_wall . v_wall: a damped grain bouncing on a vibrated frictionless floor.
// Integrated over the run (trapezoid, every step), the first equals the ledger's work of the
// wall contacts on the grains, and the difference of the two is the energy the contact
// dissipated plus what it holds elastically at the end (the ledger's split); with damping that
// difference is most of the input, so the two powers are different quantities.
#include <gtest/gtest.h>

#include <cmath>

#include "config/dem_config.hpp"
#include "scenes/scene_builder.hpp"

namespace vibro {
namespace {

// A 2 mm steel grain on a floor shaken at A = 50 um, f = 200 Hz (Gamma = 8: it bounces),
// frictionless as the seed's wall-power runs; gamma_n sets the contact's damping.
scenes::Scene bouncing_grain(double gamma_n) {
  const std::string yaml = R"(
scene:
  kind: particles
  particles:
    - {x: [0, 0, 0.0021], v: [0, 0, 0], omega: [0, 0, 0]}
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true, friction: false}
material: {kn: 6.1e7, kt: 7.0e7, gamma_n: )" +
                           std::to_string(gamma_n) +
                           R"(, gamma_t: 2.3e5, mu: 0.5, tangential_damping: true}
time: {dt: 1.0e-6, steps: 1}
drive: {amplitude: 5.0e-5, frequency: 200}
)";
  return scenes::build_scene(config::parse_dem_config(yaml, "."));
}

struct Integrals {
  double grains = 0.0, drive = 0.0;  // trapezoids of the two powers [J]
  int contact_steps = 0;
};

Integrals integrate(Simulation& sim, int steps) {
  Integrals out;
  double pg = sim.wall_power_on_grains(), pw = sim.wall_power();
  for (int k = 0; k < steps; ++k) {
    sim.step();
    const double pg1 = sim.wall_power_on_grains(), pw1 = sim.wall_power();
    out.grains += 0.5 * sim.dt() * (pg + pg1);
    out.drive += 0.5 * sim.dt() * (pw + pw1);
    out.contact_steps += sim.wall_contact_count() > 0 ? 1 : 0;
    pg = pg1;
    pw = pw1;
  }
  return out;
}

TEST(WallPowerOnGrains, IntegratesToTheLedgersWallWorkAndLeavesTheDissipation) {
  auto scene = bouncing_grain(2.9e7);
  Simulation& sim = *scene;
  const Integrals w = integrate(sim, 100000);  // 0.1 s: 20 drive periods, many impacts
  const EnergyLedger& L = sim.ledger();
  ASSERT_GT(w.contact_steps, 1000);
  ASSERT_GT(L.work_walls_injected, 0.0);
  // The ledger sums dt/4 (F^n + F^n+1).(v^n + v^n+1) a step; the trapezoid of the sampled F.v
  // gives the same sum here (measured: 8e-16 relative), so the bound is round-off over 1e5
  // steps. A frictionless wall does no rotational work: the ledger's wall work is all F.v.
  EXPECT_NEAR(w.grains, L.work_wall_contact, 1e-10 * std::abs(L.work_wall_contact));
  // The drive's input is the trapezoid of F.v_wall the ledger itself sums: equal to round-off.
  EXPECT_NEAR(w.drive, L.work_walls_injected, 1e-9 * L.work_walls_injected);
  // Input minus the work on the grain: what the contact dissipated and holds at the end.
  const double stored = sim.elastic_energy() - L.elastic_initial;
  const double dissipated = sim.dissipated_energy();
  // A damped contact: not a small term (measured: 0.82 of the input).
  EXPECT_GT(dissipated, 0.1 * L.work_walls_injected);
  EXPECT_NEAR(w.drive - w.grains, dissipated + stored, 1e-10 * L.work_walls_injected);
  // The two powers are different quantities: the seed's is below the drive's input.
  EXPECT_LT(w.grains, 0.9 * w.drive);
}

TEST(WallPowerOnGrains, WithoutDampingTheTwoPowersAgree) {
  auto scene = bouncing_grain(0.0);
  Simulation& sim = *scene;
  const Integrals w = integrate(sim, 100000);
  const EnergyLedger& L = sim.ledger();
  ASSERT_GT(w.contact_steps, 1000);
  // An undamped, frictionless contact dissipates nothing in the continuum; the integrator's
  // O(dt^2) energy error per impact is what the ledger books as dissipation (measured: -6e-7
  // of the input; bounded by 1e-5: impacts last ~50 steps of 1 us). What the drive puts in goes to
  // the grain, up to that and the elastic energy held at the end.
  const double stored = sim.elastic_energy() - L.elastic_initial;
  EXPECT_NEAR(w.drive - w.grains, stored + sim.dissipated_energy(),
              1e-10 * std::abs(L.work_walls_injected));
  EXPECT_NEAR(sim.dissipated_energy(), 0.0, 1e-5 * std::abs(L.work_walls_injected));
}

}  // namespace
}  // namespace vibro
