// Physics sanity checks of the rheometer scene in a reduced apparatus (600 grains, R = 22 mm,
// the seed's 10 x 4 vane and torque): one pour shared by all tests, then short runs from the
// saved packing. Each run is 0.2 s (2e4 steps, ~1 s); the whole file takes ~10 s.
#include "scenes/rheometer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "config/dem_config.hpp"
#include "core/errors.hpp"
#include "restart_check.hpp"
#include "run/dem_run.hpp"
#include "scenes/rheometer_packing.hpp"
#include "scenes/scene_builder.hpp"

namespace vibro {
namespace {

namespace fs = std::filesystem;

// The reduced apparatus: container slope kept near the seed's (7 mm over 17 mm vs 15 over 35),
// enough grains to bury the vane (bed top ~30 mm, vane top 20.5 mm), lid lattice ~383 members.
const char* kGeometry = R"(
  count: 600
  container: {disk_radius: 0.005, cone_height: 0.007, radius: 0.022, height: 0.07}
  blade: {center_z: 0.014}
  lid: {count: 383}
)";

std::string scene_yaml(const std::string& extra) {
  return std::string("scene:\n  kind: rheometer\n") + kGeometry + extra;
}

const fs::path& work_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("vibro_rheometer_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string packing_path() { return (work_dir() / "packing.csv").string(); }

class Rheometer : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string yaml = scene_yaml(
        "  prepare: {settle_time: 0.15, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.1},"
        " rest_time: 0.05, lid_settle_time: 0.1}\n  save_packing: " +
        packing_path() + "\ntime: {dt: 1.0e-5, transient: 0.01, measure: 0.01}\n");
    scenes::build_scene(config::parse_dem_config(yaml, "."));
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(work_dir(), ignored);
  }

  // A run from the shared packing; returns its /summary values.
  static std::map<std::string, double> run(double amplitude_m, double frequency_hz,
                                           double torque_n_m, const std::string& name) {
    std::ostringstream y;
    y << scene_yaml("") << "  packing: " << packing_path() << "\n  amplitude: " << amplitude_m
      << "\n  frequency: " << frequency_hz << "\n  torque: " << torque_n_m
      << "\ntime: {dt: 1.0e-5, transient: 0.05, measure: 0.15}\n"
      << "output: {every: 100000, observe_every: 50, trajectory: false, energy: false}\n";
    run::DemRunOptions opt;
    opt.out_path = (work_dir() / (name + ".h5")).string();
    auto v = run::run_dem(config::parse_dem_config(y.str(), "."), opt).values;
    std::cout << name << ": <Omega> = " << v["mean_omega_deg_s"] << " +- "
              << v["mean_omega_stderr_deg_s"] << " deg/s, final angle " << v["vane_final_angle_deg"]
              << " deg, K = " << v["K"] << " J, K_container = " << v["K_container"]
              << " J, Kp = " << v["Kp"] << " J, lid force " << v["lid_contact_force_mean"]
              << " N vs weight " << v["lid_weight"] << " N\n";
    return v;
  }
};

TEST_F(Rheometer, SeedTorqueDoesNotTurnTheVaneWithoutVibration) {
  auto v = run(0.0, 100.0, 0.006, "static");
  // Switching the torque on loads the contacts and the bed yields locally once: the blade
  // turns by ~1.5 deg in the first few ms (measured 1.47 deg), then stops. Over the
  // measurement window it drifts at |<Omega>| ~ 0.004 deg/s, i.e. < 0.001 deg in T; the bounds
  // allow 25x that, and are far below the shaken run's ~90 deg/s and ~20 deg.
  EXPECT_LT(std::abs(v["vane_final_angle_deg"]), 3.0);
  EXPECT_LT(std::abs(v["mean_omega_deg_s"]), 0.1);
}

TEST_F(Rheometer, StrongVibrationTurnsTheVane) {
  // A = 0.2 mm at 50 Hz: Gamma = 2.0, well above the fluidisation threshold.
  auto v = run(2.0e-4, 50.0, 0.006, "shaken");
  EXPECT_GT(v["mean_omega_deg_s"], 10.0);  // measured ~80 deg/s; the static run gives ~0
  EXPECT_GT(v["vane_final_angle_deg"], 3.0);
  EXPECT_NEAR(v["eta"], 0.006 / v["mean_omega_deg_s"], 1e-12 * v["eta"]);
  EXPECT_GT(v["K"], 1e-3 * v["Kp"]);  // the grains are agitated (measured ~0.2 Kp)
}

TEST_F(Rheometer, StaticBedCarriesTheLidsWeight) {
  auto v = run(0.0, 100.0, 0.0, "lid");
  const double weight =
      scenes::rheometer_lid_mass(
          config::parse_dem_config(scene_yaml("") + "time: {transient: 1, measure: 1}\n", ".").rheo,
          Vec3(0, 0, -9.81)) *
      9.81;
  EXPECT_NEAR(v["lid_weight"], weight, 1e-12 * weight);
  // After settling the grains push the lid up with its weight M g (measured to 4e-5; the
  // residual is the lid's slow creep on the bed); 1 % is the required accuracy.
  EXPECT_NEAR(v["lid_contact_force_mean"], weight, 0.01 * weight);
}

TEST_F(Rheometer, GranularTemperatureVanishesWithoutDrive) {
  auto v = run(0.0, 100.0, 0.0, "quiet");
  // Without drive the walls are at rest, so both frames agree bit for bit, and the residual
  // agitation of the settled bed is tiny against the confinement scale Kp = p pi r^3
  // (measured ~1e-6 Kp; a shaken bed has ~0.1 Kp).
  EXPECT_EQ(v["K"], v["K_container"]);
  EXPECT_LT(v["K"], 1e-4 * v["Kp"]);
  EXPECT_LT(v["K_container"], 1e-4 * v["Kp"]);
}

TEST_F(Rheometer, RunFromAPackingIsDeterministic) {
  // A run is a function of its config: the same config twice gives the same bits.
  auto a = run(2.0e-4, 50.0, 0.006, "det_a");
  auto b = run(2.0e-4, 50.0, 0.006, "det_b");
  EXPECT_EQ(a["mean_omega_deg_s"], b["mean_omega_deg_s"]);
  EXPECT_EQ(a["K"], b["K"]);
  EXPECT_EQ(a["lid_z_mean"], b["lid_z_mean"]);
}

// A prepared packing lists its grains along x (the threads' index ranges are then cut by
// planes, see scenes::sort_along_x), and the order is a labelling only: the same packing listed in
// reverse forms every contact sum in another order, so a run from it agrees to round-off.
TEST_F(Rheometer, PackingIsListedAlongXAndTheOrderIsALabelling) {
  const config::DemConfig base =
      config::parse_dem_config(scene_yaml("") + "time: {transient: 1, measure: 1}\n", ".");
  const scenes::RheometerPacking packing =
      scenes::read_rheometer_packing(packing_path(), base.rheo);
  const ParticleState& g = packing.grains;
  ASSERT_EQ(g.size(), 600u);
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(g.id[i], static_cast<std::int64_t>(i) + 1);
    if (i > 0) {
      EXPECT_LE(g.x[i - 1].x(), g.x[i].x()) << "grain " << i;
    }
  }
  scenes::RheometerPacking reversed = packing;
  reversed.grains = ParticleState{};
  for (std::size_t k = g.size(); k-- > 0;) {
    reversed.grains.add(static_cast<std::int64_t>(g.size() - k), g.x[k], g.v[k], g.omega[k],
                        g.radius[k], g.mass[k]);
  }
  const std::string reversed_path = (work_dir() / "packing_reversed.csv").string();
  scenes::write_rheometer_packing(reversed_path, base.rheo, reversed);
  auto run_from = [&](const std::string& path, const std::string& name) {
    std::ostringstream y;
    y << scene_yaml("") << "  packing: " << path << "\n  amplitude: 2.0e-4\n  frequency: 50"
      << "\ntime: {dt: 1.0e-5, transient: 0.001, measure: 0.004}\n"
      << "output: {every: 100000, observe_every: 10, trajectory: false, energy: false}\n";
    run::DemRunOptions opt;
    opt.out_path = (work_dir() / (name + ".h5")).string();
    return run::run_dem(config::parse_dem_config(y.str(), "."), opt).values;
  };
  auto a = run_from(packing_path(), "order_x");
  auto b = run_from(reversed_path, "order_reversed");
  auto rel = [&](const char* key) { return std::abs(a[key] - b[key]) / std::abs(a[key]); };
  std::cout << "listed along x against reversed, relative differences: K " << rel("K") << ", lid z "
            << rel("lid_z_mean") << ", <Omega> " << rel("mean_omega_deg_s") << "\n";
  // Sums in another order differ by round-off, which the bed's chaos amplifies: over these 500
  // steps measured 5e-15 (K), 2e-16 (lid z), 3e-15 (<Omega>). 1e-10 leaves four decades for
  // other compilers and instruction sets; a contact missed or counted twice in either order
  // would move K by far more.
  EXPECT_LT(rel("K"), 1e-10);
  EXPECT_LT(rel("lid_z_mean"), 1e-10);
  EXPECT_LT(rel("mean_omega_deg_s"), 1e-10);
  // Not the same bits, or the order would not have been changed at all.
  EXPECT_NE(a["K"], b["K"]);
}

TEST_F(Rheometer, PackingFromAnotherGeometryIsRefused) {
  std::string yaml = scene_yaml("  packing: " + packing_path() + "\n");
  yaml.replace(yaml.find("center_z: 0.014"), 15, "center_z: 0.013");
  yaml += "time: {transient: 0.01, measure: 0.01}\n";
  try {
    scenes::build_scene(config::parse_dem_config(yaml, "."));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("blade.center_z"), std::string::npos) << e.what();
  }
}

TEST(RheometerConfig, BadValuesNameTheirKey) {
  const std::string base = std::string("scene:\n  kind: rheometer\n");
  const std::string time = "time: {transient: 1, measure: 1}\n";
  const std::pair<std::string, std::string> cases[] = {
      {base + "  pressure: 0\n" + time, "scene.pressure"},
      {base + "  pressure: -5\n" + time, "scene.pressure"},
      {base + "  amplitude: -1e-6\n" + time, "scene.amplitude"},
      {base + "  frequency: 0\n" + time, "scene.frequency"},
      {base + "time: {transient: 0, measure: 1}\n", "time.transient"},
      {base + "time: {transient: 1, measure: -2}\n", "time.measure"},
      {base + "time: {transient: 1, measure: 1, steps: 5}\n", "time.steps"},
      {base + "  lid: {model: plate, count: 100}\n" + time, "scene.lid.count"},
      {base + "  lid: {model: glass}\n" + time, "scene.lid.model"},
      {base + "  vane_depth: 3\n" + time, "vane_depth"},
      {base + time + "drive: {amplitude: 1e-5, frequency: 10}\n", "drive"},
  };
  for (const auto& [yaml, key] : cases) {
    try {
      config::parse_dem_config(yaml, ".");
      ADD_FAILURE() << "accepted:\n" << yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  // The defaults are docs/model.md's.
  const config::DemConfig c = config::parse_dem_config(base + time, ".");
  EXPECT_EQ(c.rheo.count, 2600);
  EXPECT_EQ(c.rheo.pressure_pa, 92.0);
  EXPECT_EQ(c.rheo.torque_n_m, 0.006);
  EXPECT_EQ(c.rheo.vane_spacing_m, 1.5 * c.rheo.vane_radius_m);
  EXPECT_EQ(c.rheo.vane_center_z_m, 0.020);
  EXPECT_EQ(c.steps, 200000);  // (t0 + T) / dt
}

TEST(RheometerScene, ShallowBedFailsTheImmersionCheck) {
  // 150 grains fill the reduced container to ~12 mm only, below the vane's top (20.5 mm).
  std::string yaml = scene_yaml(
      "  prepare: {settle_time: 0.15, compact: {time: 0}, rest_time: 0.0, "
      "lid_settle_time: 0.0}\ntime: {transient: 0.01, measure: 0.01}\n");
  yaml.replace(yaml.find("count: 600"), 10, "count: 150");
  try {
    scenes::build_scene(config::parse_dem_config(yaml, "."));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.blade.center_z"), std::string::npos) << e.what();
  }
}

// The energy ledger closes with the bodies in: the change of kinetic energy of grains, lid and
// vane equals the works of gravity, contacts, bodies' contact loads, lid weight and vane torque.
TEST_F(Rheometer, EnergyLedgerClosesWithBodies) {
  std::ostringstream y;
  y << scene_yaml("") << "  packing: " << packing_path() << "\n  amplitude: 2.0e-4"
    << "\n  frequency: 50\ntime: {dt: 1.0e-5, transient: 0.01, measure: 0.04}\n"
    << "output: {every: 100000, observe_every: 50, trajectory: false, energy: true}\n";
  run::DemRunOptions opt;
  opt.out_path = (work_dir() / "ledger.h5").string();
  auto v = run::run_dem(config::parse_dem_config(y.str(), "."), opt).values;
  std::cout << "ledger with bodies: max relative residual " << v["ledger_max_relative_residual"]
            << "\n";
  // Exact discrete identities summed over ~1e3 grains and 5e3 steps: round-off only.
  EXPECT_LT(v["ledger_max_relative_residual"], 1e-12);
  EXPECT_GT(v["dissipated_energy"], 0.0);
}

// A restart from a checkpoint continues bit for bit with the lid and the vane in the scene.
TEST_F(Rheometer, CheckpointRestartIsBitwiseWithBodies) {
  std::ostringstream y;
  y << scene_yaml("") << "  packing: " << packing_path() << "\n  amplitude: 2.0e-4"
    << "\n  frequency: 50\ntime: {dt: 1.0e-5, transient: 0.01, measure: 0.01}\n";
  const config::DemConfig cfg = config::parse_dem_config(y.str(), ".");
  const auto [straight, resumed] = run_straight_and_resumed(cfg, 700, 800);
  expect_same_particles(*straight, *resumed);
  if (HasFatalFailure()) return;
  EXPECT_EQ(scenes::find_vane(*straight)->angle(), scenes::find_vane(*resumed)->angle());
  EXPECT_EQ(scenes::find_lid(*straight)->z(), scenes::find_lid(*resumed)->z());
}

// The seed's wall-power variant (its Appendix B, Figure 6): no lid, no vane, walls without
// tangential forces. The scene then holds free grains only, the walls inject energy, and the
// lab-frame agitation is that of a driven bed.
TEST_F(Rheometer, WallPowerVariantWithoutLidVaneAndWallFriction) {
  std::ostringstream y;
  y << "scene:\n  kind: rheometer\n  vane: false\n"
    << kGeometry
    << "  container: {disk_radius: 0.005, cone_height: 0.007, radius: 0.022, height: 0.07,"
       " friction: false}\n";
  std::string yaml = y.str();
  // kGeometry already has a container line; keep the one with friction (the later key).
  yaml.erase(yaml.find("  container: {disk_radius: 0.005, cone_height: 0.007, radius: 0.022, "
                       "height: 0.07}\n"),
             std::string("  container: {disk_radius: 0.005, cone_height: 0.007, radius: 0.022, "
                         "height: 0.07}\n")
                 .size());
  yaml.replace(yaml.find("  lid: {count: 383}"), 19, "  lid: {count: 383, model: none}");
  // Its own pour: a packing made around the vane has the vane's hole in it.
  yaml += std::string(
              "  prepare: {settle_time: 0.15, compact: {amplitude: 3.0e-4, frequency: 50, "
              "time: 0.1}, rest_time: 0.05, lid_settle_time: 0.1}\n  amplitude: 2.0e-4\n"
              "  frequency: 50\n") +
          "time: {dt: 1.0e-5, transient: 0.02, measure: 0.05}\n" +
          "output: {every: 100000, observe_every: 50, trajectory: false, energy: true}\n";
  const config::DemConfig cfg = config::parse_dem_config(yaml, ".");
  auto sim = scenes::build_scene(cfg);
  EXPECT_TRUE(sim->bodies().empty());
  for (const auto& w : sim->walls()) EXPECT_FALSE(w.tangential) << w.name;
  run::DemRunOptions opt;
  opt.out_path = (work_dir() / "wall_power.h5").string();
  auto v = run::run_dem(cfg, opt).values;
  std::cout << "no lid, no vane, frictionless walls: K = " << v["K"] << " J, mean wall power "
            << v["wall_power_mean"] << " W, ledger residual " << v["ledger_max_relative_residual"]
            << "\n";
  EXPECT_GT(v["work_walls_injected"], 0.0);  // the shaken walls feed the bed
  EXPECT_GT(v["K"], 0.0);
  EXPECT_LT(v["ledger_max_relative_residual"], 1e-12);
}

}  // namespace
}  // namespace vibro
