// The lattice-born bed of the rheometer (scene.prepare.insertion: {kind: lattice}; what a
// LAMMPS `lattice sc` + `create_atoms` start gives): the key's parsing and refusals, the grains
// on the nodes of a simple cubic lattice above the funnel, lowest layer first and each layer
// from the axis outwards, none on the vane, every seed the same bed, and the insertion recorded
// in the packing's sidecar (and absent from a default packing's sidecar).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "bodies/axis_rotor.hpp"
#include "config/dem_config.hpp"
#include "core/errors.hpp"
#include "scenes/rheometer_packing.hpp"
#include "scenes/scene_builder.hpp"
#include "unit/scratch_dir_fixture.hpp"

namespace vibro {
namespace {

const std::string kTime = "time: {transient: 1.0e-5, measure: 1.0e-5}\n";

std::string scene_head(const std::string& prepare) {
  return "scene:\n  kind: rheometer\n  count: 300\n"
         "  container: {disk_radius: 0.005, cone_height: 0.007, radius: 0.022, height: 0.07}\n"
         "  blade: {center_z: 0.014}\n  lid: {count: 383}\n  prepare: " +
         prepare + "\n";
}

// No time steps at all: the packing holds the inserted positions themselves.
const std::string kNoSteps = "settle_time: 0, compact: {time: 0}, rest_time: 0, lid_settle_time: 0";

TEST(LatticeInsertionConfig, DefaultIsRandomAndLatticeParses) {
  const config::DemConfig d = config::parse_dem_config(scene_head("{}") + kTime, ".");
  EXPECT_FALSE(d.rheo.lattice_insertion);
  const config::DemConfig c =
      config::parse_dem_config(scene_head("{insertion: {kind: lattice}}") + kTime, ".");
  EXPECT_TRUE(c.rheo.lattice_insertion);
  EXPECT_DOUBLE_EQ(c.rheo.lattice_spacing_m, 2.1 * c.rheo.radius_m);  // the default spacing
  const config::DemConfig s = config::parse_dem_config(
      scene_head("{insertion: {kind: lattice, spacing: 0.005}}") + kTime, ".");
  EXPECT_EQ(s.rheo.lattice_spacing_m, 0.005);
}

TEST(LatticeInsertionConfig, BadValuesNameTheirKey) {
  for (const auto& [value, key] :
       {std::pair<std::string, std::string>{"{kind: hexagonal}", "scene.prepare.insertion.kind"},
        {"{kind: lattice, spacing: 0.003}", "scene.prepare.insertion.spacing"},  // below a diameter
        {"{kind: lattice, spacing: -1}", "scene.prepare.insertion.spacing"},
        {"{spacing: 0.005}", "scene.prepare.insertion.spacing"},
        {"{kind: lattice, spasing: 0.005}", "scene.prepare.insertion.spasing"}}) {
    try {
      config::parse_dem_config(scene_head("{insertion: " + value + "}") + kTime, ".");
      ADD_FAILURE() << "accepted " << value;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

class LatticeBed : public testing::ScratchDirTest {
 protected:
  LatticeBed() : ScratchDirTest("vibro_lattice_bed_") {}

  // Prepares (without a time step) and saves the packing of `prepare`, with `seed`.
  scenes::RheometerPacking prepare(const std::string& prepare, int seed, const std::string& csv) {
    const std::string yaml = scene_head(prepare) + "  save_packing: " + csv + "\n" + kTime +
                             "seed: " + std::to_string(seed) + "\n";
    scenes::build_scene(config::parse_dem_config(yaml, "."));
    return scenes::read_rheometer_packing(
        csv, config::parse_dem_config(scene_head("{}") + kTime, ".").rheo);
  }

  std::string sidecar(const std::string& csv) {
    std::ifstream in(scenes::packing_sidecar_path(csv));
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
};

using Node = std::tuple<int, int, int>;  // (i, j, k): at (i s, j s, z_lo + k s)

TEST_F(LatticeBed, GrainsSitOnTheLatticeLowestLayersFirstOutsideTheVane) {
  const std::string prep = "{insertion: {kind: lattice}, " + kNoSteps + "}";
  const scenes::RheometerPacking pk = prepare(prep, 1, path("lattice.csv"));
  const config::RheometerSpec r = config::parse_dem_config(scene_head(prep) + kTime, ".").rheo;
  const double s = r.lattice_spacing_m, a = r.radius_m, z_lo = r.cone_height_m + a;
  ASSERT_EQ(static_cast<std::int64_t>(pk.grains.size()), r.count);

  // The vane's members, as the scene places them (blade in the x-z plane, centre on the axis).
  const auto offsets = AxisRotor::blade_offsets(r.vane_long, r.vane_high, r.vane_spacing_m);
  auto on_vane = [&](double x, double y, double z) {
    return std::any_of(offsets.begin(), offsets.end(), [&](const Vec3& o) {
      const Vec3 m = o + Vec3(0.0, 0.0, r.vane_center_z_m);
      return (m - Vec3(x, y, z)).norm() < a + r.vane_radius_m;
    });
  };

  std::set<Node> used;
  for (std::size_t n = 0; n < pk.grains.size(); ++n) {
    const Vec3& q = pk.grains.x[n];
    const double fi = q.x() / s, fj = q.y() / s, fk = (q.z() - z_lo) / s;
    const Node node{static_cast<int>(std::lround(fi)), static_cast<int>(std::lround(fj)),
                    static_cast<int>(std::lround(fk))};
    EXPECT_NEAR(fi, std::get<0>(node), 1e-9) << n;
    EXPECT_NEAR(fj, std::get<1>(node), 1e-9) << n;
    EXPECT_NEAR(fk, std::get<2>(node), 1e-9) << n;
    EXPECT_LE(std::hypot(q.x(), q.y()), r.container_radius_m - a + 1e-12) << n;
    EXPECT_FALSE(on_vane(q.x(), q.y(), q.z())) << n;
    EXPECT_TRUE(pk.grains.v[n].isZero()) << n;
    EXPECT_TRUE(used.insert(node).second) << "two grains on one node " << n;
  }

  // Every free node (inside R - r, outside the vane) of the layers below the top one is used;
  // in the top layer the used nodes lie no farther from the axis than the unused ones.
  int top = 0;
  for (const Node& u : used) top = std::max(top, std::get<2>(u));
  const int n_xy = static_cast<int>((r.container_radius_m - a) / s) + 1;
  long long farthest_used = -1, nearest_unused = 1LL << 60;
  for (int k = 0; k <= top; ++k) {
    for (int j = -n_xy; j <= n_xy; ++j) {
      for (int i = -n_xy; i <= n_xy; ++i) {
        const double x = i * s, y = j * s, z = z_lo + k * s;
        if (std::hypot(x, y) > r.container_radius_m - a || on_vane(x, y, z)) continue;
        const bool is_used = used.count(Node{i, j, k}) > 0;
        if (k < top) {
          EXPECT_TRUE(is_used) << i << " " << j << " " << k;
        } else if (is_used) {
          farthest_used = std::max(farthest_used, static_cast<long long>(i * i + j * j));
        } else {
          nearest_unused = std::min(nearest_unused, static_cast<long long>(i * i + j * j));
        }
      }
    }
  }
  EXPECT_GT(top, 2);                     // 300 grains fill several layers of about 70 nodes
  EXPECT_LT(nearest_unused, 1LL << 60);  // the top layer is only partly filled
  EXPECT_LE(farthest_used, nearest_unused);

  // The sidecar records the insertion.
  EXPECT_NE(sidecar(path("lattice.csv")).find("  insertion: {kind: lattice, spacing: 0.0042"),
            std::string::npos)
      << sidecar(path("lattice.csv"));
  EXPECT_EQ(pk.preparation.lattice_spacing_m, s);
}

TEST_F(LatticeBed, EverySeedGivesTheSameBedAndRandomInsertionIsUnchanged) {
  const std::string prep = "{insertion: {kind: lattice}, " + kNoSteps + "}";
  const scenes::RheometerPacking a = prepare(prep, 1, path("a.csv"));
  const scenes::RheometerPacking b = prepare(prep, 7, path("b.csv"));
  ASSERT_EQ(a.grains.size(), b.grains.size());
  for (std::size_t n = 0; n < a.grains.size(); ++n) EXPECT_EQ(a.grains.x[n], b.grains.x[n]) << n;

  // The default (random insertion): seeds differ, the sidecar has no insertion line, and
  // `kind: random` spelled out is the same bed, bit for bit.
  const scenes::RheometerPacking r1 = prepare("{" + kNoSteps + "}", 1, path("r1.csv"));
  const scenes::RheometerPacking r7 = prepare("{" + kNoSteps + "}", 7, path("r7.csv"));
  const scenes::RheometerPacking rk =
      prepare("{insertion: {kind: random}, " + kNoSteps + "}", 1, path("rk.csv"));
  EXPECT_EQ(sidecar(path("r1.csv")).find("insertion"), std::string::npos);
  EXPECT_TRUE(std::isnan(r1.preparation.lattice_spacing_m));
  bool differ = false;
  for (std::size_t n = 0; n < r1.grains.size(); ++n) {
    differ = differ || r1.grains.x[n] != r7.grains.x[n];
    EXPECT_EQ(r1.grains.x[n], rk.grains.x[n]) << n;
  }
  EXPECT_TRUE(differ);
}

TEST_F(LatticeBed, TooFewNodesIsRefusedNamingTheSpacing) {
  // 300 grains at 10 mm spacing: about 13 nodes a layer, 6 layers below 70 mm.
  try {
    prepare("{insertion: {kind: lattice, spacing: 0.01}, " + kNoSteps + "}", 1, path("x.csv"));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.prepare.insertion.spacing"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("scene.count = 300"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vibro
