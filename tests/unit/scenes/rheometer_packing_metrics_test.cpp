// The solid fraction of a rheometer packing (scenes/rheometer_packing_metrics.hpp): the
// container volume below a height, the bed height from either lid model, the record in the
// packing's sidecar, and an older sidecar without the record still loading, with the metrics
// computed from its grains and the preparation marked unknown.
#include "scenes/rheometer_packing_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <string>

#include "config/dem_config.hpp"
#include "core/errors.hpp"
#include "io/h5_reader.hpp"
#include "run/dem_run.hpp"
#include "scenes/rheometer_packing.hpp"
#include "scenes/scene_builder.hpp"
#include "unit/scratch_dir_fixture.hpp"

namespace vibro {
namespace {

constexpr double kPi = std::numbers::pi;

config::RheometerSpec seed_spec() {
  config::RheometerSpec r;  // defaults (docs/model.md): funnel 10 -> 45 mm over 15 mm, R = 45 mm
  r.count = 4;
  return r;
}

TEST(PackingMetrics, ContainerVolumeIsFunnelPlusCylinder) {
  const config::RheometerSpec r = seed_spec();
  // The whole funnel, a frustum: pi h (r0^2 + r0 R + R^2) / 3 (4.04e-5 m^3).
  const double funnel = kPi * 0.015 * (0.01 * 0.01 + 0.01 * 0.045 + 0.045 * 0.045) / 3.0;
  EXPECT_NEAR(scenes::rheometer_container_volume_below(r, 0.015), funnel, 1e-15);
  EXPECT_NEAR(funnel, 4.04e-5, 0.01e-5);
  // Above it the cylinder: pi R^2 per metre (6.36e-3 m^3 per metre).
  EXPECT_NEAR(scenes::rheometer_container_volume_below(r, 0.031),
              funnel + kPi * 0.045 * 0.045 * 0.016, 1e-15);
  // Halfway up the funnel: a frustum from 10 mm to 27.5 mm radius over 7.5 mm.
  EXPECT_NEAR(scenes::rheometer_container_volume_below(r, 0.0075),
              kPi * 0.0075 * (1e-4 + 0.01 * 0.0275 + 0.0275 * 0.0275) / 3.0, 1e-15);
  EXPECT_EQ(scenes::rheometer_container_volume_below(r, 0.0), 0.0);
  EXPECT_EQ(scenes::rheometer_container_volume_below(r, -0.01), 0.0);
}

TEST(PackingMetrics, SeedArithmeticOfTheBedHeight) {
  // docs/model.md, Apparatus: 2600 grains of 2 mm radius (8.71e-5 m^3) under a bed top at 31 mm are
  // "a solid fraction near 0.60", at 35.5 mm "near 0.51"; exactly, 8.71e-5 / (4.04e-5 + 6.36e-3 *
  // 0.016) = 0.612 and 8.71e-5 / (4.04e-5 + 6.36e-3 * 0.0205) = 0.510.
  config::RheometerSpec r = seed_spec();
  const double vg = 2600 * 4.0 / 3.0 * kPi * 8e-9;
  EXPECT_NEAR(vg / scenes::rheometer_container_volume_below(r, 0.031), 0.612, 0.001);
  EXPECT_NEAR(vg / scenes::rheometer_container_volume_below(r, 0.0355), 0.510, 0.001);
}

ParticleState four_grains() {
  ParticleState g;
  const double m = 0.27e-3;
  g.add(1, Vec3(0.0, 0.0, 0.002), Vec3::Zero(), Vec3::Zero(), 0.002, m);
  g.add(2, Vec3(0.02, 0.0, 0.017), Vec3(0.1, 0, 0), Vec3::Zero(), 0.002, m);
  g.add(3, Vec3(0.0, 0.02, 0.017), Vec3::Zero(), Vec3(0, 0, 1), 0.002, m);
  g.add(4, Vec3(0.0, 0.0, 0.021), Vec3::Zero(), Vec3::Zero(), 0.002, m);
  return g;
}

TEST(PackingMetrics, BedHeightIsTheLidUnderside) {
  const config::RheometerSpec r = seed_spec();
  const ParticleState g = four_grains();
  const double vg = 4 * 4.0 / 3.0 * kPi * 8e-9;
  // Sphere lid: its z is the members' centre plane, the underside a member radius lower.
  const scenes::PackingMetrics s = scenes::measure_packing(r, g, 0.025, false);
  EXPECT_DOUBLE_EQ(s.bed_height_m, 0.025 - r.lid_radius_m);
  EXPECT_DOUBLE_EQ(s.lid_z_m, 0.025);
  EXPECT_DOUBLE_EQ(s.bed_top_m, 0.023);
  EXPECT_NEAR(s.grain_volume_m3, vg, 1e-20);
  EXPECT_NEAR(s.solid_fraction, vg / scenes::rheometer_container_volume_below(r, 0.023), 1e-15);
  // Plate: z is the underside itself.
  const scenes::PackingMetrics p = scenes::measure_packing(r, g, 0.023, true);
  EXPECT_DOUBLE_EQ(p.bed_height_m, 0.023);
  EXPECT_DOUBLE_EQ(p.solid_fraction, s.solid_fraction);
}

// Strips the packing record and the preparation from a sidecar: what vibro wrote before them.
void make_old_sidecar(const std::string& csv) {
  std::ifstream in(scenes::packing_sidecar_path(csv));
  std::stringstream old;
  std::string line;
  bool skip = false;
  while (std::getline(in, line)) {
    if (line.rfind("packing:", 0) == 0) {
      skip = true;
      continue;
    }
    if (line.rfind("# solid_fraction", 0) == 0 || line.rfind("# the lid", 0) == 0) continue;
    if (skip && line.rfind("  ", 0) == 0) continue;
    skip = false;
    for (const char* k :
         {"  settle_time", "  pour_shake", "  compact", "  rest_time", "  lid_settle_time"}) {
      if (line.rfind(k, 0) == 0) skip = true;
    }
    if (skip) {
      skip = false;
      continue;
    }
    old << line << "\n";
  }
  in.close();
  std::ofstream(scenes::packing_sidecar_path(csv)) << old.str();
}

class PackingSidecar : public testing::ScratchDirTest {
 protected:
  PackingSidecar() : ScratchDirTest("vibro_packing_metrics_") {}
};

scenes::RheometerPacking recorded_packing(const config::RheometerSpec& r) {
  scenes::RheometerPacking pk;
  pk.grains = four_grains();
  pk.lid_z_m = 0.025;
  pk.metrics = scenes::measure_packing(r, pk.grains, pk.lid_z_m, false);
  pk.metrics_recorded = true;
  pk.preparation = scenes::preparation_of(r);
  return pk;
}

TEST_F(PackingSidecar, RecordRoundTrips) {
  config::RheometerSpec r = seed_spec();
  r.pour_shake_amplitude_m = 1e-3;
  r.pour_shake_frequency_hz = 60.0;
  r.pour_shake_duration_s = 0.75;
  r.pour_shake_taper_s = 0.5;
  const scenes::RheometerPacking pk = recorded_packing(r);
  scenes::write_rheometer_packing(path("p.csv"), r, pk);
  const scenes::RheometerPacking back = scenes::read_rheometer_packing(path("p.csv"), r);
  EXPECT_TRUE(back.metrics_recorded);
  EXPECT_EQ(back.metrics.solid_fraction, pk.metrics.solid_fraction);  // 17 digits: exact
  EXPECT_EQ(back.metrics.bed_height_m, pk.metrics.bed_height_m);
  EXPECT_EQ(back.metrics.bed_top_m, pk.metrics.bed_top_m);
  ASSERT_TRUE(back.preparation.known);
  EXPECT_EQ(back.preparation.pour_shake_amplitude_m, 1e-3);
  EXPECT_EQ(back.preparation.pour_shake_frequency_hz, 60.0);
  EXPECT_EQ(back.preparation.pour_shake_duration_s, 0.75);
  EXPECT_EQ(back.preparation.pour_shake_taper_s, 0.5);
  EXPECT_EQ(back.preparation.compact_time_s, r.compact_time_s);
}

TEST_F(PackingSidecar, OlderSidecarLoadsWithMetricsComputedAndPreparationUnknown) {
  const config::RheometerSpec r = seed_spec();
  const scenes::RheometerPacking pk = recorded_packing(r);
  scenes::write_rheometer_packing(path("p.csv"), r, pk);
  make_old_sidecar(path("p.csv"));
  std::ifstream side(scenes::packing_sidecar_path(path("p.csv")));
  const std::string text((std::istreambuf_iterator<char>(side)), std::istreambuf_iterator<char>());
  ASSERT_EQ(text.find("solid_fraction"), std::string::npos) << text;
  ASSERT_EQ(text.find("pour_shake"), std::string::npos) << text;
  ASSERT_NE(text.find("lid_z"), std::string::npos) << text;
  const scenes::RheometerPacking back = scenes::read_rheometer_packing(path("p.csv"), r);
  EXPECT_FALSE(back.metrics_recorded);
  EXPECT_FALSE(back.preparation.known);
  EXPECT_TRUE(std::isnan(back.preparation.pour_shake_duration_s));
  // The grains and lid height are written with 17 digits: the computed metrics equal the
  // recorded ones up to the last bit of a sum of 4 volumes.
  EXPECT_NEAR(back.metrics.solid_fraction, pk.metrics.solid_fraction,
              1e-14 * pk.metrics.solid_fraction);
  EXPECT_EQ(back.metrics.bed_height_m, pk.metrics.bed_height_m);
}

// A small bed (200 grains, R = 22 mm, no vane) poured, and runs from its packing: /summary
// carries the packing's record, or, from an older sidecar, the metrics computed on load.
TEST_F(PackingSidecar, RunSummaryCarriesThePackingRecord) {
  const std::string geometry =
      "scene:\n  kind: rheometer\n  vane: false\n  count: 200\n"
      "  container: {disk_radius: 0.005, cone_height: 0.007, radius: 0.022, height: 0.07}\n"
      "  lid: {count: 383}\n";
  const std::string csv = path("bed.csv");
  scenes::build_scene(config::parse_dem_config(
      geometry +
          "  prepare: {settle_time: 0.15, pour_shake: {amplitude: 5.0e-4, duration: 0.02,"
          " taper: 0.02},"
          " compact: {time: 0}, rest_time: 0, lid_settle_time: 0.05}\n  save_packing: " +
          csv + "\ntime: {transient: 1.0e-5, measure: 1.0e-5}\n",
      "."));
  const scenes::RheometerPacking pk = scenes::read_rheometer_packing(
      csv, config::parse_dem_config(geometry + "time: {transient: 1, measure: 1}\n", ".").rheo);
  ASSERT_TRUE(pk.metrics_recorded);
  const std::string run_yaml = geometry + "  packing: " + csv + "\n  amplitude: 1.0e-5\n" +
                               "time: {transient: 2.0e-4, measure: 2.0e-4}\n" +
                               "output: {every: 1000, observe_every: 10, trajectory: false}\n";
  run::DemRunOptions opt;
  opt.out_path = path("a.h5");
  run::run_dem(config::parse_dem_config(run_yaml, "."), opt);
  auto v = io::read_summary(opt.out_path);
  EXPECT_EQ(v["packing_solid_fraction"], pk.metrics.solid_fraction);
  EXPECT_EQ(v["packing_bed_height_m"], pk.metrics.bed_height_m);
  EXPECT_EQ(v["packing_lid_z_m"], pk.lid_z_m);
  EXPECT_EQ(v["packing_metrics_recorded"], 1.0);
  EXPECT_EQ(v["packing_preparation_known"], 1.0);
  EXPECT_EQ(v["packing_pour_shake_amplitude_m"], 5e-4);
  EXPECT_EQ(v["packing_pour_shake_taper_s"], 0.02);
  // 200 grains settled in the small funnel: a bed (random packings of spheres lie between
  // about 0.55 and 0.64, lower near walls and under a lid), not a gas nor denser than crystal.
  EXPECT_GT(pk.metrics.solid_fraction, 0.4);
  EXPECT_LT(pk.metrics.solid_fraction, 0.74);  // nor denser than close packing

  make_old_sidecar(csv);
  opt.out_path = path("b.h5");
  run::run_dem(config::parse_dem_config(run_yaml, "."), opt);
  v = io::read_summary(opt.out_path);
  EXPECT_EQ(v["packing_metrics_recorded"], 0.0);
  EXPECT_EQ(v["packing_preparation_known"], 0.0);
  // Unknown: left out of /summary (a summary holds no NaN).
  EXPECT_EQ(v.count("packing_pour_shake_amplitude_m"), 0u);
  // Computed on load from the same 17-digit grains: equal up to the summation's round-off.
  EXPECT_NEAR(v["packing_solid_fraction"], pk.metrics.solid_fraction,
              1e-12 * pk.metrics.solid_fraction);
}

TEST(PourShakeConfig, KeysParseAndBadValuesNameTheirKey) {
  const std::string head = "scene:\n  kind: rheometer\n  prepare:\n    pour_shake: ";
  const std::string time = "\ntime: {transient: 1, measure: 1}\n";
  const config::DemConfig c = config::parse_dem_config(
      head + "{amplitude: 1.0e-3, frequency: 40, duration: 0.5, taper: 0.25}" + time, ".");
  EXPECT_EQ(c.rheo.pour_shake_amplitude_m, 1e-3);
  EXPECT_EQ(c.rheo.pour_shake_frequency_hz, 40.0);
  EXPECT_EQ(c.rheo.pour_shake_duration_s, 0.5);
  EXPECT_EQ(c.rheo.pour_shake_taper_s, 0.25);
  for (const auto& [value, key] : {std::pair<std::string, std::string>{
                                       "{amplitude: -1}", "scene.prepare.pour_shake.amplitude"},
                                   {"{frequency: 0}", "scene.prepare.pour_shake.frequency"},
                                   {"{duration: -0.1}", "scene.prepare.pour_shake.duration"},
                                   {"{taper: -1}", "scene.prepare.pour_shake.taper"},
                                   {"{time: 1}", "time"}}) {
    try {
      config::parse_dem_config(head + value + time, ".");
      ADD_FAILURE() << "accepted " << value;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace vibro
