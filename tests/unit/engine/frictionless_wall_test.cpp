// Walls with `friction: false` push only along their normal (the seed's variant for measuring
// the walls' power input): a grain sliding and spinning on such a floor keeps its horizontal
// velocity and its spin exactly, while on a normal floor friction changes both.
#include <gtest/gtest.h>

#include "config/dem_config.hpp"
#include "scenes/scene_builder.hpp"

namespace vibro {
namespace {

std::unique_ptr<Simulation> sliding_grain(bool friction) {
  const std::string yaml = std::string(R"(
scene:
  kind: particles
  particles:
    - {x: [0, 0, 0.00199], v: [0.05, 0.02, 0], omega: [3, -4, 5]}
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true, friction: )") +
                           (friction ? "true" : "false") + R"(}
time: {dt: 1.0e-6, steps: 1}
drive: {amplitude: 1.0e-5, frequency: 100}
)";
  return scenes::build_scene(config::parse_dem_config(yaml, ".")).sim;
}

TEST(FrictionlessWall, KeepsTangentialVelocityAndSpin) {
  auto sim = sliding_grain(false);
  sim->run(20000);  // 20 ms on a vibrating floor, in contact throughout
  const auto& p = sim->particles();
  EXPECT_GT(sim->wall_contact_count(), 0);
  EXPECT_EQ(p.v[0].x(), 0.05);
  EXPECT_EQ(p.v[0].y(), 0.02);
  EXPECT_EQ(p.omega[0], Vec3(3, -4, 5));
  EXPECT_EQ(p.torque[0], Vec3::Zero());
}

TEST(FrictionlessWall, NormalWallDoesChangeThem) {
  auto sim = sliding_grain(true);
  sim->run(20000);
  const auto& p = sim->particles();
  // Friction (mu = 0.5) acts over the 20 ms of contact: the slip velocity changes by far more
  // than 1 % (it reaches rolling), so this control shows the test above can fail.
  EXPECT_GT(std::abs(p.v[0].x() - 0.05), 5e-4);
  EXPECT_GT((p.omega[0] - Vec3(3, -4, 5)).norm(), 0.1);
}

}  // namespace
}  // namespace vibro
