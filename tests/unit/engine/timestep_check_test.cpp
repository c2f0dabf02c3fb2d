// Robustness: hard impacts at the default dt stay finite and rebound, a dt too coarse for the
// contact is refused with the numbers, deep initial overlaps never produce NaN, and a NaN that
// appears is reported with the grain and the quantity.
#include "engine/timestep_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "config/dem_config.hpp"
#include "core/errors.hpp"
#include "engine/simulation.hpp"
#include "scenes/scene_builder.hpp"
#include "unit/test_helpers.hpp"

namespace vibro {
namespace {

bool all_finite(const ParticleState& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.x[i].allFinite() || !p.v[i].allFinite() || !p.omega[i].allFinite()) return false;
  }
  return true;
}

TEST(Stability, GrainGrainImpactAtFiveMetersPerSecond) {
  // t_c(5 m/s) ~ 0.2 ms: ~20 steps at the default dt = 1e-5.
  for (const Material& mat : {Material{}, test::elastic_material()}) {
    const test::ImpactResult r = test::run_head_on(5.0, mat, 1e-5);
    ASSERT_TRUE(std::isfinite(r.v_rel_after) && std::isfinite(r.ke_after));
    EXPECT_GT(r.v_rel_after, 0.5) << "the grains must rebound (e > 0.1)";
    // Energy may not grow: elastic runs keep it to Verlet's O((dt/t_c)^2) ~ 0.3 %.
    EXPECT_LE(r.ke_after, r.ke_before * (1.0 + 1e-2));
    EXPECT_GT(r.contact_time, 10 * 1e-5) << "contact resolved by > 10 steps";
  }
  // With damping, energy strictly drops.
  EXPECT_LT(test::run_head_on(5.0, Material{}, 1e-5).ke_after,
            0.9 * test::run_head_on(5.0, Material{}, 1e-5).ke_before);
}

// A grain thrown at a wall at 5 m/s; returns the rebound speed, checks finiteness.
double wall_rebound(const Wall& wall, const Vec3& x0, const Vec3& v0, const Material& mat,
                    double* ke_ratio) {
  SimulationSetup s;
  const double m = test::sphere_mass(test::kRadius, test::kDensity);
  s.particles.add(1, x0, v0, Vec3::Zero(), test::kRadius, m);
  s.walls.push_back(wall);
  s.material = mat;
  s.gravity = Vec3::Zero();
  Simulation sim(s);
  sim.setup();
  const double ke0 = sim.kinetic_energy_translational();
  // 1 mm to the wall at 5 m/s (20 steps), ~25 steps of contact, then away; 300 steps end
  // well before an elastic rebound could cross the 9 cm container and hit the far side.
  for (int k = 0; k < 300; ++k) {
    sim.step();
    EXPECT_TRUE(all_finite(sim.particles())) << "step " << k;
  }
  EXPECT_EQ(sim.wall_contact_count(), 0) << "the grain must have left the wall";
  *ke_ratio = (sim.kinetic_energy_translational() + sim.kinetic_energy_rotational()) / ke0;
  return sim.particles().v[0].dot(-v0.normalized());
}

TEST(Stability, GrainWallImpactAtFiveMetersPerSecond) {
  const double r = test::kRadius;
  for (const Material& mat : {Material{}, test::elastic_material()}) {
    double ke_ratio = 0.0;
    const Wall floor = test::make_wall(Plane{Vec3::Zero(), Vec3::UnitZ()}, "floor");
    const double up = wall_rebound(floor, Vec3(0, 0, r + 1e-3), Vec3(0, 0, -5.0), mat, &ke_ratio);
    EXPECT_GT(up, 0.5) << "rebound from the floor";
    EXPECT_LE(ke_ratio, 1.0 + 1e-2);  // Verlet O((dt/t_c)^2) for the elastic case
    const Wall cyl = test::make_wall(Cylinder{0.045}, "cylinder");
    const double in =
        wall_rebound(cyl, Vec3(0.045 - r - 1e-3, 0, 0.01), Vec3(5.0, 0, 0), mat, &ke_ratio);
    EXPECT_GT(in, 0.5) << "rebound from the cylinder";
    EXPECT_LE(ke_ratio, 1.0 + 1e-2);
  }
}

const std::string kTwoGrains = R"(scene:
  kind: particles
  particles:
    - {id: 1, x: [0, 0, 0]}
    - {id: 2, x: [0.005, 0, 0]}
gravity: [0, 0, 0]
time: {dt: 1.0e-4, steps: 10}
)";

TEST(Stability, CoarseDtIsRefusedWithTheNumbers) {
  const config::DemConfig c = config::parse_dem_config(kTwoGrains, ".");
  // The stiffest contact the check assumes: two default grains at max_impact_velocity = 1 m/s.
  const double m = test::sphere_mass(test::kRadius, test::kDensity);
  const double k = c.material.kn * std::sqrt(0.5 * test::kRadius);
  const double d_max = std::pow(5.0 * 0.5 * m * 1.0 / (4.0 * k), 0.4);
  const double t_c = 2.94 * d_max / 1.0;
  const double steps = t_c / 1e-4;
  ASSERT_LT(steps, 10.0) << "test setup: dt must be too coarse";
  try {
    scenes::build_scene(c);
    ADD_FAILURE() << "dt = 1e-4 accepted with " << steps << " steps per contact";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    std::ostringstream digits;  // the steps per contact, truncated to 2 decimals
    digits.setf(std::ios::fixed);
    digits.precision(2);
    digits << std::floor(steps * 100.0) / 100.0;
    for (const std::string& n :
         {std::string("time.dt"), std::string("0.0001"), digits.str(), std::string("10")}) {
      EXPECT_NE(msg.find(n), std::string::npos) << "'" << msg << "' lacks '" << n << "'";
    }
  }
  // The drive period is checked too: 20 kHz at dt = 1e-5 is 5 steps per period.
  std::string yaml = kTwoGrains;
  yaml.replace(yaml.find("dt: 1.0e-4"), 10, "dt: 1.0e-5");
  yaml += "drive: {amplitude: 1.0e-7, frequency: 20000}\n";
  try {
    scenes::build_scene(config::parse_dem_config(yaml, "."));
    ADD_FAILURE() << "5 steps per drive period accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("drive period"), std::string::npos) << e.what();
  }
}

TEST(Stability, CoarseDtCheckUsesTheLightestGrains) {
  // Two light grains (1000 kg/m^3) and a heavy one: the light pair has the shortest contact,
  // t_c ~ m*^(2/5), (1000/8057)^0.4 = 0.43 x the steel pair's. dt = 2e-5 resolves the steel
  // pair with ~14 steps (accepted with a warning) but the light pair with only ~6: refuse.
  const std::string yaml = R"(scene:
  kind: particles
  particles:
    - {id: 1, x: [0, 0, 0], density: 1000}
    - {id: 2, x: [0.005, 0, 0], density: 1000}
    - {id: 3, x: [0.010, 0, 0], density: 8057}
gravity: [0, 0, 0]
time: {dt: 2.0e-5, steps: 10}
)";
  const double m_light = test::sphere_mass(test::kRadius, 1000.0);
  const double t_light = hertz_contact_time(Material{}.kn, 0.5 * test::kRadius, 0.5 * m_light, 1.0);
  ASSERT_LT(t_light / 2e-5, 10.0) << "test setup: the light pair must be under-resolved";
  bool refused = false;
  try {
    scenes::build_scene(config::parse_dem_config(yaml, "."));
  } catch (const InputError& e) {
    refused = true;
    EXPECT_NE(std::string(e.what()).find("time.dt"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(refused) << "dt = 2e-5 accepted although two 1000 kg/m^3 grains get "
                       << t_light / 2e-5 << " steps per contact";
}

// Runs `yaml` (a particles scene) for `steps`: either everything stays finite, or the run stops
// with a RuntimeFailure naming the grains, the step and the overlap. Returns the message.
std::string run_or_fail_cleanly(const std::string& yaml, int steps, const std::string& who) {
  const config::DemConfig c = config::parse_dem_config(yaml, ".");
  try {
    auto sim = scenes::build_scene(c);
    for (int k = 0; k < steps; ++k) {
      sim->step();
      if (!all_finite(sim->particles())) {
        ADD_FAILURE() << "non-finite state at step " << k << " without a RuntimeFailure";
        return "";
      }
    }
    return "";
  } catch (const RuntimeFailure& e) {
    const std::string msg = e.what();
    for (const std::string& n : {who, std::string("step"), std::string("overlap")}) {
      EXPECT_NE(msg.find(n), std::string::npos) << "'" << msg << "' lacks '" << n << "'";
    }
    return msg;
  }
}

TEST(Stability, DeepInitialOverlapRunsOrStopsCleanly) {
  auto scene = [](double distance, double tolerance) {
    std::ostringstream s;
    s << "scene:\n  kind: particles\n  overlap_tolerance: " << tolerance
      << "\n  particles:\n    - {id: 1, x: [0, 0, 0]}\n    - {id: 2, x: [" << distance
      << ", 0, 0]}\ngravity: [0, 0, 0]\ntime: {dt: 1.0e-5, steps: 10}\n";
    return s.str();
  };
  // 30 % of the radius (below the 50 % runtime limit): the grains fly apart, all finite.
  const std::string msg30 = run_or_fail_cleanly(scene(0.0034, 0.5), 500, "grains 1 and 2");
  EXPECT_EQ(msg30, "") << "a 30 % overlap is within the runtime limit and should just run";
  // 60 % (beyond the limit): stops, at step 0, naming the pair.
  const std::string msg60 = run_or_fail_cleanly(scene(0.0028, 1.0), 500, "grains 1 and 2");
  EXPECT_NE(msg60, "") << "a 60 % overlap exceeds stability.max_overlap_ratio = 0.5";
  // A grain deep in the floor (40 % of its radius): accepted by the input check today, so it
  // must at least run finite or stop cleanly.
  const std::string wall_yaml = R"(scene:
  kind: particles
  walls: [{type: plane, point: [0, 0, 0]}]
  particles: [{id: 4, x: [0, 0, 0.0012]}]
time: {dt: 1.0e-5, steps: 10}
)";
  try {
    run_or_fail_cleanly(wall_yaml, 500, "grain 4");
  } catch (const InputError& e) {
    // The better answer (wall overlaps checked like pair overlaps): refused, naming the grain.
    EXPECT_NE(std::string(e.what()).find("grain 4"), std::string::npos) << e.what();
  }
}

TEST(Stability, InjectedNanIsReportedWithGrainAndQuantity) {
  auto make = []() {
    SimulationSetup s;
    const double m = test::sphere_mass(test::kRadius, test::kDensity);
    for (int i = 0; i < 4; ++i) {
      s.particles.add(10 + i, Vec3(0.01 * i, 0, 0.05), Vec3::Zero(), Vec3::Zero(), test::kRadius,
                      m);
    }
    return s;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Angular velocity: grain 12.
  {
    Simulation sim(make());
    sim.setup();
    sim.run(3);
    sim.mutable_particles().omega[2].y() = nan;
    try {
      sim.step();
      ADD_FAILURE() << "NaN angular velocity not detected";
    } catch (const RuntimeFailure& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("grain 12"), std::string::npos) << msg;
      EXPECT_NE(msg.find("angular velocity"), std::string::npos) << msg;
      EXPECT_NE(msg.find("step 4"), std::string::npos) << msg;
    }
  }
  // Velocity: grain 13. The drift spreads it to the position within the same step; the report
  // must still name the velocity, where the NaN came from.
  Simulation sim(make());
  sim.setup();
  sim.run(3);
  sim.mutable_particles().v[3].x() = nan;
  std::string msg;
  try {
    sim.step();
    ADD_FAILURE() << "NaN velocity not detected";
  } catch (const RuntimeFailure& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("grain 13"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not finite"), std::string::npos) << msg;
  EXPECT_NE(msg.find("velocity"), std::string::npos) << msg;
}

}  // namespace
}  // namespace vibro
