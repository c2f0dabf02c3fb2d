// The rheometer with the flat-plate lid (scene.lid.model: plate) in the reduced apparatus of
// rheometer_test.cpp (600 grains, R = 22 mm): one pour settled under the plate, shared by all
// tests, then short runs from it. The whole file takes ~15 s.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "bodies/plate_lid.hpp"
#include "config/dem_config.hpp"
#include "convert/lammps_export.hpp"
#include "core/errors.hpp"
#include "restart_check.hpp"
#include "run/dem_run.hpp"
#include "scenes/rheometer.hpp"
#include "scenes/scene_builder.hpp"

namespace vibro {
namespace {

namespace fs = std::filesystem;

// rheometer_test.cpp's reduced geometry, with the plate instead of the 383 glued spheres.
const char* kGeometry = R"(
  count: 600
  container: {disk_radius: 0.005, cone_height: 0.007, radius: 0.022, height: 0.07}
  blade: {center_z: 0.014}
  lid: {model: plate}
)";
const char* kPrepare =
    "  prepare: {settle_time: 0.15, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.1},"
    " rest_time: 0.05, lid_settle_time: 0.1}\n";

std::string scene_yaml(const std::string& extra) {
  return std::string("scene:\n  kind: rheometer\n") + kGeometry + extra;
}

const fs::path& work_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("vibro_rheo_plate_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string packing_path() { return (work_dir() / "packing.csv").string(); }

std::string run_yaml(double amplitude_m, double frequency_hz, double torque_n_m,
                     const std::string& time_and_output) {
  std::ostringstream y;
  y << scene_yaml("") << "  packing: " << packing_path() << "\n  amplitude: " << amplitude_m
    << "\n  frequency: " << frequency_hz << "\n  torque: " << torque_n_m << "\n"
    << time_and_output;
  return y.str();
}

class RheometerPlate : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenes::build_scene(
        config::parse_dem_config(scene_yaml(kPrepare) + "  save_packing: " + packing_path() +
                                     "\ntime: {dt: 1.0e-5, transient: 0.01, measure: 0.01}\n",
                                 "."));
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(work_dir(), ignored);
  }
  static std::map<std::string, double> run(const std::string& yaml, const std::string& name) {
    run::DemRunOptions opt;
    opt.out_path = (work_dir() / (name + ".h5")).string();
    return run::run_dem(config::parse_dem_config(yaml, "."), opt).values;
  }
};

TEST_F(RheometerPlate, SceneHasAPlateAndNoLidMembers) {
  auto sim = scenes::build_scene(config::parse_dem_config(
      run_yaml(0.0, 100.0, 0.0, "time: {transient: 0.01, measure: 0.01}\n"), "."));
  auto lid = std::dynamic_pointer_cast<PlateLid>(scenes::find_lid(*sim));
  ASSERT_TRUE(lid);
  EXPECT_TRUE(lid->members().empty());
  // 600 grains and the 40 vane members are the only particles; the plate is the 4th wall.
  EXPECT_EQ(sim->particles().size(), 640u);
  ASSERT_EQ(sim->walls().size(), 4u);
  EXPECT_EQ(sim->walls()[3].name, "lid (plate)");
  // It was settled on the bed: its underside is below the highest grain's top (the grains
  // indent it) but by less than a grain radius.
  double top = -1.0;
  for (std::size_t i = 0; i < 600; ++i) {
    top = std::max(top, sim->particles().x[i].z() + sim->particles().radius[i]);
  }
  EXPECT_LT(lid->z(), top);
  EXPECT_GT(lid->z(), top - 0.002);
}

TEST_F(RheometerPlate, StaticBedCarriesThePlatesWeight) {
  auto v = run(run_yaml(0.0, 100.0, 0.0,
                        "time: {dt: 1.0e-5, transient: 0.05, measure: 0.15}\n"
                        "output: {every: 100000, observe_every: 50, trajectory: false, "
                        "energy: false}\n"),
               "static");
  const double weight = 92.0 * M_PI * 0.022 * 0.022;  // p pi R^2 = M g
  std::cout << "plate on a static bed: force " << v["lid_contact_force_mean"] << " N vs weight "
            << v["lid_weight"] << " N, K = " << v["K"] << " J\n";
  EXPECT_NEAR(v["lid_weight"], weight, 1e-12 * weight);
  // As for the sphere lid (rheometer_test.cpp): at rest the grains carry M g; the residual is
  // the plate's slow creep into the settling bed. 1 % is the required accuracy.
  EXPECT_NEAR(v["lid_contact_force_mean"], weight, 0.01 * weight);
  EXPECT_LT(v["K"], 1e-4 * v["Kp"]);  // and the bed is quiet
}

// (c) The ledger closes to round-off with the plate: the grains' and plate's kinetic energy
// changes equal the works of gravity, contacts (grain side: wall contacts; plate side: its
// contact load), the plate's weight and the vane's torque.
TEST_F(RheometerPlate, EnergyLedgerClosesWithThePlate) {
  auto v = run(run_yaml(2.0e-4, 50.0, 0.006,
                        "time: {dt: 1.0e-5, transient: 0.01, measure: 0.04}\n"
                        "output: {every: 100000, observe_every: 50, trajectory: false, "
                        "energy: true}\n"),
               "ledger");
  std::cout << "ledger with the plate: max relative residual " << v["ledger_max_relative_residual"]
            << ", lid force " << v["lid_contact_force_mean"] << " N\n";
  // Exact discrete identities summed over ~600 grains and 5e3 steps: round-off only.
  EXPECT_LT(v["ledger_max_relative_residual"], 1e-12);
  EXPECT_GT(v["dissipated_energy"], 0.0);
}

// (d) A restart from a checkpoint continues bit for bit with the plate (its height, velocity,
// reaction and wall-list reference) and the grain-plate tangential histories.
TEST_F(RheometerPlate, CheckpointRestartIsBitwise) {
  const config::DemConfig cfg = config::parse_dem_config(
      run_yaml(2.0e-4, 50.0, 0.006, "time: {dt: 1.0e-5, transient: 0.01, measure: 0.01}\n"), ".");
  const auto [straight, resumed] = run_straight_and_resumed(cfg, 700, 800);
  expect_same_particles(*straight, *resumed);
  if (HasFatalFailure()) return;
  EXPECT_EQ(scenes::find_lid(*straight)->z(), scenes::find_lid(*resumed)->z());
  EXPECT_EQ(scenes::find_lid(*straight)->vz(), scenes::find_lid(*resumed)->vz());
  EXPECT_EQ(scenes::find_lid(*straight)->contact_force_z(),
            scenes::find_lid(*resumed)->contact_force_z());
  EXPECT_EQ(scenes::find_vane(*straight)->angle(), scenes::find_vane(*resumed)->angle());
  EXPECT_EQ(straight->ledger().work_body_contacts, resumed->ledger().work_body_contacts);
}

// The plate's reaction is summed per thread and then in thread order: bitwise for a fixed
// thread count, and equal to the one-thread run up to the order of the sums.
TEST_F(RheometerPlate, ThreadedReactionMatchesOneThread) {
  const config::DemConfig cfg = config::parse_dem_config(
      run_yaml(2.0e-4, 50.0, 0.006, "time: {dt: 1.0e-5, transient: 0.01, measure: 0.01}\n"), ".");
  auto one = scenes::build_scene(cfg);
  auto two_a = scenes::build_scene(cfg, {}, 2);
  auto two_b = scenes::build_scene(cfg, {}, 2);
  ASSERT_GT(two_a->threads(), 1) << "built without OpenMP?";
  one->run(1000);
  two_a->run(1000);
  two_b->run(1000);
  const auto lid1 = scenes::find_lid(*one), lid2 = scenes::find_lid(*two_a);
  EXPECT_EQ(lid2->z(), scenes::find_lid(*two_b)->z());
  EXPECT_EQ(lid2->contact_force_z(), scenes::find_lid(*two_b)->contact_force_z());
  // Round-off of reordered sums (1e-16 per step) amplified over 1000 steps of a dense bed:
  // as in tests/unit/engine/simulation_threads_test.cpp, 1e-11 m is 1000x the expected divergence.
  // The force
  // (~0.14 N, from ~50 stiff contacts) is the more sensitive: 1e-6 relative.
  EXPECT_NEAR(lid1->z(), lid2->z(), 1e-11);
  EXPECT_NEAR(lid1->contact_force_z(), lid2->contact_force_z(),
              1e-6 * std::abs(lid1->contact_force_z()));
}

TEST_F(RheometerPlate, ShakenBedTurnsTheVane) {
  // Gamma = 2.0 as in rheometer_test.cpp's StrongVibrationTurnsTheVane (sphere lid: ~80 deg/s).
  auto v = run(run_yaml(2.0e-4, 50.0, 0.006,
                        "time: {dt: 1.0e-5, transient: 0.05, measure: 0.15}\n"
                        "output: {every: 100000, observe_every: 50, trajectory: false, "
                        "energy: false}\n"),
               "shaken");
  std::cout << "plate lid, A = 0.2 mm, f = 50 Hz: <Omega> = " << v["mean_omega_deg_s"] << " +- "
            << v["mean_omega_stderr_deg_s"] << " deg/s, K = " << v["K"] << " J (Kp " << v["Kp"]
            << "), lid z " << v["lid_z_mean"] << " m\n";
  EXPECT_GT(v["mean_omega_deg_s"], 10.0);
  EXPECT_GT(v["K"], 1e-3 * v["Kp"]);
}

TEST_F(RheometerPlate, PackingSettledUnderSpheresIsRefused) {
  // The same geometry with the sphere lid must not read the plate's packing (and vice versa):
  // the lids' z mean different things and the bed was settled under a different load.
  std::string yaml = run_yaml(0.0, 100.0, 0.0, "time: {transient: 0.01, measure: 0.01}\n");
  yaml.replace(yaml.find("model: plate"), 12, "model: spheres");
  try {
    scenes::build_scene(config::parse_dem_config(yaml, "."));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.lid.model"), std::string::npos) << e.what();
  }
}

// (e) Bad input names its key.
TEST(RheometerPlateConfig, SphereOnlyKeysAndBadPressureNameTheirKey) {
  const std::string base = "scene:\n  kind: rheometer\n";
  const std::string time = "time: {transient: 1, measure: 1}\n";
  const std::pair<std::string, std::string> cases[] = {
      {base + "  lid: {model: plate, count: 1773}\n" + time, "scene.lid.count"},
      {base + "  lid: {model: plate, radius: 0.002}\n" + time, "scene.lid.radius"},
      {base + "  lid: {model: plate}\n  pressure: 0\n" + time, "scene.pressure"},
      {base + "  lid: {model: plate}\n  pressure: -92\n" + time, "scene.pressure"},
  };
  for (const auto& [yaml, key] : cases) {
    try {
      config::parse_dem_config(yaml, ".");
      ADD_FAILURE() << "accepted:\n" << yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  // The gap applies to both lids; a plate config with it is fine.
  const config::DemConfig c =
      config::parse_dem_config(base + "  lid: {model: plate, gap: 1.0e-4}\n" + time, ".");
  EXPECT_EQ(c.rheo.lid_model, config::LidModel::kPlate);
  EXPECT_EQ(c.rheo.lid_gap_m, 1.0e-4);
  // LAMMPS has no wall with a mass: the export is refused up front, naming the key.
  try {
    convert::check_scene_exportable(c);
    ADD_FAILURE() << "plate lid accepted for export";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.lid.model"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no LAMMPS"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vibro
