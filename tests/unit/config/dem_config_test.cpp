// Config validation: every bad input is an InputError that names the key path and the value;
// the scene builder refuses overlapping grains and grains outside the container by id; a
// particles_file CSV reaches the simulation unchanged.
#include "config/dem_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "scenes/scene_builder.hpp"
#include "unit/test_helpers.hpp"

namespace vibro {
namespace {

// A valid two-grain scene in a floored cylinder; tests edit one line of it.
const std::string kBase = R"(scene:
  kind: particles
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
    - {type: cylinder, axis: z, radius: 0.02}
  particles:
    - {id: 1, x: [0, 0, 0.01]}
    - {id: 2, x: [0.005, 0, 0.01], v: [-0.1, 0, 0], radius: 0.002, density: 8057}
time: {dt: 1.0e-5, steps: 100}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  if (pos == std::string::npos)
    ADD_FAILURE() << "test setup: '" << from << "' not in config";
  else
    text.replace(pos, from.size(), to);
  return text;
}

// Parses `yaml` expecting an InputError whose message contains every one of `needles`.
void expect_input_error(const std::string& yaml, std::initializer_list<std::string> needles,
                        const std::string& base_dir = ".") {
  try {
    config::parse_dem_config(yaml, base_dir);
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& n : needles) {
      EXPECT_NE(msg.find(n), std::string::npos) << "message '" << msg << "' lacks '" << n << "'";
    }
  }
}

TEST(DemConfig, BaseConfigParsesWithDefaults) {
  const config::DemConfig c = config::parse_dem_config(kBase, ".");
  EXPECT_EQ(c.kind, config::SceneKind::kParticles);
  ASSERT_EQ(c.particles.size(), 2u);
  EXPECT_EQ(c.particles[1].v, Vec3(-0.1, 0, 0));
  EXPECT_EQ(c.particles[0].radius_m, 0.002);  // default grain, docs/model.md
  EXPECT_EQ(c.particles[0].density_kg_m3, 8057.0);
  ASSERT_EQ(c.walls.size(), 2u);
  EXPECT_EQ(c.walls[1].shape.index(), 1u);
  EXPECT_EQ(c.dt_s, 1e-5);
  EXPECT_EQ(c.steps, 100);
  EXPECT_EQ(c.material.kn, 6.1e7);  // docs/model.md, Grains and contacts
  EXPECT_EQ(c.material.gamma_n, 2.9e7);
  EXPECT_EQ(c.material.mu, 0.5);
  EXPECT_EQ(c.gravity, Vec3(0, 0, -9.81));
  // duration instead of steps: steps = duration / dt.
  const auto d = config::parse_dem_config(
      replace(kBase, "time: {dt: 1.0e-5, steps: 100}", "time: {dt: 1.0e-5, duration: 0.0123}"),
      ".");
  EXPECT_EQ(d.steps, 1230);
}

TEST(DemConfig, UnknownKeys) {
  expect_input_error(kBase + "colour: blue\n", {"colour"});
  expect_input_error(replace(kBase, "steps: 100}", "steps: 100, dtt: 1}"), {"time.dtt"});
  // An extra misspelt key beside the right one.
  expect_input_error(replace(kBase, "radius: 0.02}", "radius: 0.02, radiuss: 0.03}"),
                     {"scene.walls[1].radiuss"});
  expect_input_error(replace(kBase, "{id: 1, x: [0, 0, 0.01]}", "{id: 1, x: [0, 0, 0.01], m: 1}"),
                     {"scene.particles[0].m"});
}

TEST(DemConfig, MisspeltRequiredKeyIsNamed) {
  // The misspelling replaces the required key: the user's key must appear in the message.
  const std::string yaml = replace(kBase, "radius: 0.02}", "radiuss: 0.02}");
  try {
    config::parse_dem_config(yaml, ".");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("scene.walls[1].radius"), std::string::npos) << msg;
    EXPECT_NE(msg.find("radiuss"), std::string::npos) << msg;
  }
}

TEST(DemConfig, WrongTypes) {
  expect_input_error(replace(kBase, "dt: 1.0e-5", "dt: \"abc\""), {"time.dt", "abc"});
  expect_input_error(replace(kBase, "steps: 100", "steps: 1.5"), {"time.steps", "1.5"});
  expect_input_error(replace(kBase, "x: [0, 0, 0.01]", "x: [0, 0]"),
                     {"scene.particles[0].x", "list of 2"});
  expect_input_error(replace(kBase, "x: [0, 0, 0.01]", "x: [0, zero, 0.01]"),
                     {"scene.particles[0].x", "zero"});
  expect_input_error(replace(kBase, "kind: particles", "kind: marbles"), {"scene.kind", "marbles"});
  expect_input_error(kBase + "material: {mu: lots}\n", {"material.mu", "lots"});
  expect_input_error(kBase + "output: {energy: maybe}\n", {"output.energy", "maybe"});
  expect_input_error("scene: [1, 2]\n", {"scene", "list"});
  expect_input_error("scene: {kind: particles\n", {"YAML"});
}

TEST(DemConfig, NonPositiveValues) {
  // Grain radius and density, inline.
  expect_input_error(replace(kBase, "radius: 0.002,", "radius: 0,"),
                     {"scene.particles[1].radius", "0"});
  expect_input_error(replace(kBase, "radius: 0.002,", "radius: -0.002,"),
                     {"scene.particles[1].radius", "-0.002"});
  expect_input_error(replace(kBase, "density: 8057", "density: 0"),
                     {"scene.particles[1].density", "0"});
  expect_input_error(replace(kBase, "density: 8057", "density: -5"),
                     {"scene.particles[1].density", "-5"});
  // Time step.
  expect_input_error(replace(kBase, "dt: 1.0e-5", "dt: 0"), {"time.dt", "0"});
  expect_input_error(replace(kBase, "dt: 1.0e-5", "dt: -1.0e-5"), {"time.dt", "-1e-05"});
  expect_input_error(replace(kBase, "dt: 1.0e-5", "dt: .nan"), {"time.dt", "nan"});
  // Wall radius, material, steps.
  expect_input_error(replace(kBase, "radius: 0.02}", "radius: -0.02}"),
                     {"scene.walls[1].radius", "-0.02"});
  expect_input_error(kBase + "material: {kn: -1}\n", {"material.kn", "-1"});
  expect_input_error(replace(kBase, "steps: 100", "steps: -3"), {"time.steps", "negative"});
  // Shaken box grain radius.
  const std::string box = R"(scene:
  kind: shaken_box
  count: 10
  radius: -0.001
  insert: {radius: 0.01, zmin: 0.0, zmax: 0.05}
  walls: [{type: plane, point: [0, 0, 0]}]
time: {dt: 1.0e-5, steps: 10}
)";
  expect_input_error(box, {"scene.radius", "-0.001"});
  expect_input_error(replace(box, "count: 10", "count: 0"), {"scene.count", "0"});
}

TEST(DemConfig, MissingRequiredKeys) {
  expect_input_error(replace(kBase, "  kind: particles\n", ""), {"scene.kind", "missing"});
  expect_input_error(replace(kBase, "{id: 1, x: [0, 0, 0.01]}", "{id: 1}"),
                     {"scene.particles[0].x", "missing"});
  expect_input_error(replace(kBase, "radius: 0.02}", "}"), {"scene.walls[1].radius", "missing"});
  expect_input_error(replace(kBase, "time: {dt: 1.0e-5, steps: 100}", "time: {dt: 1.0e-5}"),
                     {"time.steps", "duration"});
  expect_input_error(replace(kBase, "{type: plane, ", "{"), {"scene.walls[0].type", "missing"});
}

TEST(DemConfig, StepsAndDurationBothGiven) {
  expect_input_error(replace(kBase, "steps: 100}", "steps: 100, duration: 0.001}"),
                     {"time.steps", "duration"});
}

// --- Scene builder --------------------------------------------------------------------------

void expect_build_error(const std::string& yaml, std::initializer_list<std::string> needles) {
  const config::DemConfig c = config::parse_dem_config(yaml, ".");
  try {
    scenes::build_scene(c);
    ADD_FAILURE() << "scene built:\n" << yaml;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& n : needles) {
      EXPECT_NE(msg.find(n), std::string::npos) << "message '" << msg << "' lacks '" << n << "'";
    }
  }
}

TEST(SceneBuilder, RefusesOverlapsBeyondTolerance) {
  // Grains 5 and 9, centres 3.9 mm apart: overlap 0.1 mm = 5 % of the radius > 0.1 %.
  const std::string yaml =
      replace(replace(kBase, "{id: 1, x: [0, 0, 0.01]}", "{id: 5, x: [0, 0, 0.01]}"),
              "{id: 2, x: [0.005, 0, 0.01]", "{id: 9, x: [0.0039, 0, 0.01]");
  expect_build_error(yaml, {"grains 5 and 9", "overlap", "0.05"});
  // Raised tolerance: accepted.
  const config::DemConfig ok = config::parse_dem_config(
      replace(yaml, "kind: particles\n", "kind: particles\n  overlap_tolerance: 0.06\n"), ".");
  EXPECT_NO_THROW(scenes::build_scene(ok));
}

TEST(SceneBuilder, RefusesGrainsOutsideWalls) {
  // Grain 2 outside the cylinder (radius 20 mm) at 25 mm from the axis.
  expect_build_error(replace(kBase, "x: [0.005, 0, 0.01]", "x: [0.025, 0, 0.01]"),
                     {"grain 2", "scene.walls[1] (cylinder)"});
  // Grain 1 below the floor.
  expect_build_error(replace(kBase, "x: [0, 0, 0.01]", "x: [0, 0, -0.01]"),
                     {"grain 1", "scene.walls[0] (plane)"});
}

TEST(SceneBuilder, ParticlesFileRoundTrip) {
  test::TempDir dir("csv_roundtrip");
  // Values that need all 17 digits to survive.
  struct Row {
    std::int64_t id;
    Vec3 x, v, w;
    double r, rho;
  };
  const Row rows[] = {
      {3, Vec3(0.1 / 3, -0.01 / 7, 0.01 + 1e-17), Vec3(1.0 / 3, 0, -2.0 / 3),
       Vec3(10.0 / 3, 1e-3, -7.0), 0.002 / 3.0 * 2.0, 8057.0 / 3.0},
      {11, Vec3(-0.005, 0.004 / 3, 0.02), Vec3(0, 0, 0), Vec3(0, 0, 0), 0.0015, 2500.0}};
  std::ostringstream csv;
  csv << "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density\n" << std::setprecision(17);
  for (const Row& r : rows) {
    csv << r.id << ',' << r.x.x() << ',' << r.x.y() << ',' << r.x.z() << ',' << r.v.x() << ','
        << r.v.y() << ',' << r.v.z() << ',' << r.w.x() << ',' << r.w.y() << ',' << r.w.z() << ','
        << r.r << ',' << r.rho << '\n';
  }
  test::write_text(dir.file("grains.csv"), csv.str());
  // Relative path: resolved against the config's directory (base_dir).
  const std::string yaml = R"(scene:
  kind: particles
  walls: [{type: plane, point: [0, 0, 0]}]
  particles_file: grains.csv
time: {dt: 1.0e-6, steps: 10}
)";
  const config::DemConfig c = config::parse_dem_config(yaml, dir.str());
  ASSERT_EQ(c.particles.size(), 2u);
  auto sim = scenes::build_scene(c);
  const ParticleState& p = sim->particles();
  ASSERT_EQ(p.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const Row& r = rows[i];
    EXPECT_EQ(p.id[i], r.id);
    EXPECT_EQ(p.x[i], r.x);  // 17 significant digits round-trip doubles exactly
    EXPECT_EQ(p.v[i], r.v);
    EXPECT_EQ(p.omega[i], r.w);
    EXPECT_EQ(p.radius[i], r.r);
    EXPECT_NEAR(p.mass[i], test::sphere_mass(r.r, r.rho), 1e-15 * p.mass[i]);  // 4 flops
  }
  // Malformed files are input errors naming the file and the row.
  test::write_text(dir.file("bad.csv"), "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density\n1,2,3\n");
  expect_input_error(replace(yaml, "grains.csv", "bad.csv"), {"bad.csv", "row 2"}, dir.str());
  expect_input_error(replace(yaml, "grains.csv", "missing.csv"), {"missing.csv"}, dir.str());
}

}  // namespace
}  // namespace vibro
