// A pour's free fall enters the time-step check (issue 24 leftovers): grains released at rest in
// the shaken box's insertion region or above the rheometer's funnel hit the floor at
// sqrt(2 |g| h) (plus the walls' speed while the pour is shaken); dt is checked for that impact,
// and a pour from too high for dt is refused naming the key that sets its height, before any grain
// is inserted. The shipped configs' pours are accepted; a packing (a settled bed) is no pour.
#include <gtest/gtest.h>

#include <string>

#include "config/dem_config.hpp"
#include "core/errors.hpp"
#include "scenes/scene_builder.hpp"
#include "scenes/shaken_box.hpp"

namespace vibro {
namespace {

// The InputError's message, or "" if `f` does not throw one.
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A small rheometer at the engine's fast-mode dt (10 steps per Hertz contact at 1 m/s: 2.8e-5 s).
std::string rheometer(const std::string& container, const std::string& prepare = "{}") {
  return "scene:\n  kind: rheometer\n  count: 300\n  vane: false\n  container: " + container +
         "\n  prepare: " + prepare + "\ntime: {dt: 2.5e-5, transient: 0.01, measure: 0.01}\n";
}

std::string box(double zmax) {
  return "scene:\n  kind: shaken_box\n  count: 50\n  radius: 0.002\n"
         "  insert: {center: [0, 0], radius: 0.02, zmin: 0.005, zmax: " +
         std::to_string(zmax) +
         "}\n  walls:\n    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}\n"
         "    - {type: cylinder, axis: z, radius: 0.025, zmin: 0.0, zmax: 3.0}\n"
         "time: {dt: 2.5e-5, duration: 0.005}\n";
}

// What rheometer.cpp checks before a random pour: the highest centre a radius below the top.
void check_rheometer_pour(const config::DemConfig& c) {
  const config::RheometerSpec& r = c.rheo;
  scenes::check_pour_height(c, r.container_height_m - r.radius_m, r.radius_m,
                            scenes::sphere_mass(r.radius_m, r.density_kg_m3));
}

TEST(PourHeight, ShippedConfigsAreAccepted) {
  const std::string src = VIBRO_SOURCE_DIR;
  // The shaken bed inserts up to 12.5 cm high and lands at 1.54 m/s, resolved at dt = 1e-5 s.
  const config::DemConfig bed = config::load_dem_config(src + "/examples/shaken_bed.yaml");
  ParticleState grains;
  scenes::insert_random(bed, grains);
  EXPECT_EQ(refusal([&] { scenes::check_dt(bed, grains); }), "");
  for (const char* name :
       {"/examples/rheometer_short.yaml", "/workflow/config/dem/rheometer.yaml"}) {
    const config::DemConfig c = config::load_dem_config(src + name);
    EXPECT_EQ(refusal([&] { check_rheometer_pour(c); }), "") << name;
  }
  // The default container at the fast mode's dt (10.5 steps per contact at the pour's 1.37 m/s).
  const config::DemConfig fast = config::parse_dem_config(rheometer("{}"), ".");
  EXPECT_EQ(refusal([&] { check_rheometer_pour(fast); }), "");
  ParticleState few;
  EXPECT_EQ(refusal([&] { scenes::insert_random(config::parse_dem_config(box(0.1), "."), few); }),
            "");
}

TEST(PourHeight, PourFromFarTooHighIsRefusedNamingItsKey) {
  // 2 m: 6.26 m/s at the floor, 7.7 steps per contact at dt = 2.5e-5 s.
  const config::DemConfig tall = config::parse_dem_config(rheometer("{height: 2.0}"), ".");
  std::string e = refusal([&] { check_rheometer_pour(tall); });
  EXPECT_TRUE(has(e,
                  "config key 'scene.container.height' is 2 m: the pour releases grains up to "
                  "1.996 m above the lowest floor (z = 0 m), which they hit at sqrt(2 |g| h) = "
                  "6.25792 m/s"))
      << e;
  EXPECT_TRUE(has(e, "with only 7.72471 steps, expected at least 10")) << e;
  EXPECT_TRUE(has(e, "lower scene.container.height")) << e;

  ParticleState grains;
  const config::DemConfig high = config::parse_dem_config(box(2.0), ".");
  e = refusal([&] { scenes::insert_random(high, grains); });
  EXPECT_TRUE(has(e, "config key 'scene.insert.zmax' is 2 m: the pour releases grains")) << e;
  EXPECT_EQ(grains.size(), 0u);  // refused before any grain was inserted

  // A lattice's top layer is where its grains fall from: check_dt names the spacing.
  const config::DemConfig lattice =
      config::parse_dem_config(rheometer("{height: 2.5}", "{insertion: {kind: lattice}}"), ".");
  ParticleState layer;
  layer.add(1, Vec3(0.0, 0.0, 2.0), Vec3::Zero(), Vec3::Zero(), 0.002,
            scenes::sphere_mass(0.002, 8057.0));
  e = refusal([&] { scenes::check_dt(lattice, layer); });
  EXPECT_TRUE(has(e, "config key 'scene.prepare.insertion.spacing' is 0.0042 m")) << e;
}

TEST(PourHeight, ShakenPourAddsTheWallsSpeed) {
  // 12 cm: 1.51 m/s alone (10.3 steps per contact), refused with the walls' 0.31 m/s on top.
  const config::DemConfig still = config::parse_dem_config(rheometer("{height: 0.12}"), ".");
  EXPECT_EQ(refusal([&] { check_rheometer_pour(still); }), "");
  const config::DemConfig shaken = config::parse_dem_config(
      rheometer("{height: 0.12}",
                "{pour_shake: {amplitude: 1.0e-3, frequency: 50, duration: 0.1}}"),
      ".");
  const std::string e = refusal([&] { check_rheometer_pour(shaken); });
  EXPECT_TRUE(has(e, "plus the walls' 0.314159 m/s while the pour is shaken")) << e;
}

TEST(PourHeight, PackingIsNoPourAndPlacedGrainsKeepTheirLimit) {
  // A settled bed read from a packing does not fall: only max_impact_velocity applies.
  config::DemConfig packed = config::parse_dem_config(rheometer("{height: 2.0}"), ".");
  packed.rheo.packing_path = "pack.csv";
  ParticleState high;
  high.add(1, Vec3(0.0, 0.0, 1.9), Vec3::Zero(), Vec3::Zero(), 0.002,
           scenes::sphere_mass(0.002, 8057.0));
  EXPECT_EQ(refusal([&] { scenes::check_dt(packed, high); }), "");
  // Kind particles: a grain may not fall faster than time.max_impact_velocity (issue 24.4).
  const config::DemConfig placed = config::parse_dem_config(
      "scene:\n  kind: particles\n  walls:\n    - {type: plane, point: [0, 0, 0], normal: [0, 0, "
      "1]}\n  particles:\n    - {id: 1, x: [0, 0, 20.0]}\ntime: {dt: 1.0e-5, steps: 10}\n",
      ".");
  ParticleState one;
  one.add(1, Vec3(0.0, 0.0, 20.0), Vec3::Zero(), Vec3::Zero(), 0.002,
          scenes::sphere_mass(0.002, 8057.0));
  const std::string e = refusal([&] { scenes::check_dt(placed, one); });
  EXPECT_TRUE(has(e, "falls onto it at sqrt(2 |g| h) = 19.8")) << e;
}

}  // namespace
}  // namespace vibro
