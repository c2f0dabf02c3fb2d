// What a viewer and a reader of the numbers get from a run: the trajectory split into free
// grains and body members with species and id, the LAMMPS dump built from it (id, type, radius),
// XDMF references that resolve from wherever the .xdmf lies, and a unit on every number of the
// file (observables, /summary, /parameters), with the vane angle in degrees in the series and in
// the snapshots alike. The last tests run two small rheometers (600 grains, ~1 s each).
#include "convert/lammps_dump.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>  // cross products
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "convert/container_surface.hpp"
#include "core/errors.hpp"
#include "io/h5_reader.hpp"
#include "io/h5md_writer.hpp"
#include "unit/scratch_dir_fixture.hpp"

namespace vibro::io {
namespace {

namespace fs = std::filesystem;

class ViewingOutputTest : public testing::ScratchDirTest {
 protected:
  ViewingOutputTest() : ScratchDirTest("vibro_viewing_") {}
};

// Five particles: grains 0 and 2, vane members 1 and 4, a lid member 3 (interleaved on purpose:
// the groups must gather the right rows).
const std::vector<std::int64_t> kBody = {-1, 0, -1, 1, 0};
const std::vector<std::string> kNames = {"vane", "lid"};
const std::vector<double> kRadius = {0.002, 0.0021, 0.0022, 0.0023, 0.0024};

// Exactly representable, distinct per particle, element and frame.
std::vector<Vec3> values(int frame, double scale) {
  std::vector<Vec3> v;
  for (int i = 0; i < 5; ++i) v.emplace_back(scale * i, scale * frame, 0.125 * scale * (i + frame));
  return v;
}

void write_split_run(const std::string& file) {
  H5mdWriter w(file, "vibro", "test");
  w.set_observable_units({{"lid_z", "m"}});
  w.write_static_particle_data(kRadius, {1, 2, 3, 4, 5}, kBody, kNames);
  for (int k = 0; k < 2; ++k) {
    w.append_frame(100 * k, 0.5 * k, values(k, 1.0), values(k, 2.0), values(k, 4.0));
    w.append_observable("lid_z", 100 * k, 0.5 * k, 0.03);
  }
  w.append_observable("unnamed_unit", 0, 0.0, 1.0);
  w.set_observable_units({{"unnamed_unit", "N"}});  // after creation: still applied
  w.finalize();
}

TEST_F(ViewingOutputTest, TrajectoryPutsEachBodyInItsOwnGroupWithSpeciesAndId) {
  const std::string file = path("run.h5");
  write_split_run(file);
  EXPECT_EQ(convert::trajectory_groups(file), (std::vector<std::string>{"grains", "lid", "vane"}));
  const std::map<std::string, std::vector<int>> members = {
      {"grains", {0, 2}}, {"vane", {1, 4}}, {"lid", {3}}};
  const std::map<std::string, std::int64_t> species = {{"grains", 1}, {"vane", 2}, {"lid", 3}};
  for (const auto& [group, indices] : members) {
    SCOPED_TRACE(group);
    ASSERT_EQ(frame_count(file, "position", group), 2);
    EXPECT_EQ(read_frame_steps(file, "velocity", group), (std::vector<std::int64_t>{0, 100}));
    EXPECT_EQ(read_frame_times(file, "angular_velocity", group), (std::vector<double>{0, 0.5}));
    const auto ids = read_particle_integers(file, "id", group);
    const auto kinds = read_particle_integers(file, "species", group);
    const auto radius = read_particle_property(file, "radius", group);
    ASSERT_EQ(ids.size(), indices.size());
    for (std::size_t k = 0; k < indices.size(); ++k) {
      const int i = indices[k];
      EXPECT_EQ(ids[k], i + 1);
      EXPECT_EQ(kinds[k], species.at(group));
      EXPECT_EQ(radius[k], kRadius[i]);
      for (int frame = 0; frame < 2; ++frame) {
        EXPECT_EQ(read_frame(file, "position", frame, group)[k], values(frame, 1.0)[i]);
        EXPECT_EQ(read_frame(file, "angular_velocity", frame, group)[k], values(frame, 4.0)[i]);
      }
    }
  }
  EXPECT_EQ(read_string_attributes(file, "/observables/lid_z/value").at("unit"), "m");
  EXPECT_EQ(read_string_attributes(file, "/observables/unnamed_unit/value").at("unit"), "N");
}

// The rows of each frame of a LAMMPS text dump: id -> the whole line's numbers.
std::vector<std::map<long, std::vector<double>>> parse_dump(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::map<long, std::vector<double>>> frames;
  long atoms = 0;
  while (std::getline(in, line)) {
    if (line == "ITEM: NUMBER OF ATOMS") {
      std::getline(in, line);
      atoms = std::stol(line);
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      EXPECT_EQ(line, "ITEM: ATOMS id type radius x y z vx vy vz omegax omegay omegaz");
      frames.emplace_back();
      long previous_id = 0;
      for (long a = 0; a < atoms && std::getline(in, line); ++a) {
        std::istringstream row(line);
        std::vector<double> numbers;
        for (double x; row >> x;) numbers.push_back(x);
        const long id = static_cast<long>(numbers.at(0));
        EXPECT_GT(id, previous_id) << "rows in id order";
        previous_id = id;
        frames.back()[id] = numbers;
      }
    }
  }
  return frames;
}

TEST_F(ViewingOutputTest, DumpJoinsTheGroupsInIdOrderWithTypeAndRadius) {
  const std::string file = path("run.h5");
  write_split_run(file);
  EXPECT_EQ(convert::write_lammps_dump(file, path("run.dump")), 2);
  const auto frames = parse_dump(path("run.dump"));
  ASSERT_EQ(frames.size(), 2u);
  const std::vector<double> type = {1, 2, 1, 3, 2};
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(frames[k].size(), 5u);
    for (int i = 0; i < 5; ++i) {
      const auto& row = frames[k].at(i + 1);
      EXPECT_EQ(row[1], type[i]);
      EXPECT_EQ(row[2], kRadius[i]);  // 17 digits: the double round-trips exactly
      EXPECT_EQ(row[3], values(k, 1.0)[i].x());
      EXPECT_EQ(row[4], values(k, 1.0)[i].y());
      EXPECT_EQ(row[8], values(k, 2.0)[i].z());
      EXPECT_EQ(row[11], values(k, 4.0)[i].z());
    }
  }
  // Only frames in [from, to].
  EXPECT_EQ(convert::write_lammps_dump(file, path("late.dump"), 0.25, 1.0), 1);
}

TEST_F(ViewingOutputTest, SnapshotTypesFollowTheBodyNamesNotTheirOrder) {
  // A run whose only body is the lid: its members are type 3 (lid), as in a run with a vane.
  const std::string file = path("snap.h5");
  {
    H5mdWriter w(file, "vibro", "test");
    w.write_snapshot_static({0.002, 0.002, 0.002}, {1, 1, 1}, {0, -1, 0}, {"lid"});
    const std::vector<Vec3> x = {Vec3(1, 2, 3), Vec3(4, 5, 6), Vec3(7, 8, 9)};
    w.append_snapshot(10, 0.1, x, x, x, {{"lid_z", "m", 0.03}});
    w.finalize();
  }
  EXPECT_EQ(read_particle_integers(file, "species", "snapshots"),
            (std::vector<std::int64_t>{3, 1, 3}));
  EXPECT_EQ(convert::write_lammps_dump(file, path("snap.dump"), -1e300, 1e300,
                                       convert::DumpSource::kSnapshots),
            1);
  const auto frames = parse_dump(path("snap.dump"));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].at(1)[1], 3);
  EXPECT_EQ(frames[0].at(2)[1], 1);
  EXPECT_EQ(frames[0].at(3)[5], 9);
  // This file has no trajectory, and a trajectory-only file no snapshots: named input errors.
  EXPECT_THROW(convert::write_lammps_dump(file, path("none.dump")), InputError);
  write_split_run(path("run.h5"));
  try {
    convert::write_lammps_dump(path("run.h5"), path("none.dump"), -1e300, 1e300,
                               convert::DumpSource::kSnapshots);
    ADD_FAILURE() << "no error for a file without snapshots";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("output.snapshots"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path("none.dump")));
}

// Every HDF reference of an XDMF file, resolved the way a reader does: relative to the folder
// of the XDMF file.
void expect_references_resolve(const fs::path& xdmf, const fs::path& h5) {
  std::ifstream in(xdmf);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::regex item(R"(Format="HDF">([^<:]+):([^<]+)</DataItem>)");
  int references = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), item); it != std::sregex_iterator();
       ++it) {
    const fs::path named((*it)[1].str());
    const fs::path resolved = named.is_absolute() ? named : xdmf.parent_path() / named;
    ASSERT_TRUE(fs::exists(resolved)) << xdmf << " names " << named;
    EXPECT_TRUE(fs::equivalent(resolved, h5)) << resolved;
    EXPECT_TRUE(has_object(h5.string(), (*it)[2].str())) << (*it)[2].str();
    ++references;
  }
  // 3 groups x 2 frames x (3 elements + radius + species + id).
  EXPECT_EQ(references, 36) << xdmf;
}

TEST_F(ViewingOutputTest, XdmfReferencesResolveFromAnyFolder) {
  fs::create_directories(dir_ / "runs");
  fs::create_directories(dir_ / "views" / "deep");
  const fs::path h5 = dir_ / "runs" / "run.h5";
  write_split_run(h5.string());
  // Beside the file, in another branch of the tree, and with a detour in the HDF5 path.
  convert::write_xdmf_sidecar(h5.string(), (dir_ / "runs" / "run.xdmf").string());
  convert::write_xdmf_sidecar((dir_ / "views" / ".." / "runs" / "run.h5").string(),
                              (dir_ / "views" / "deep" / "run.xdmf").string());
  expect_references_resolve(dir_ / "runs" / "run.xdmf", h5);
  expect_references_resolve(dir_ / "views" / "deep" / "run.xdmf", h5);
  EXPECT_EQ(convert::xdmf_reference(h5.string(), (dir_ / "views" / "deep" / "v.xdmf").string()),
            "../../runs/run.h5");
  EXPECT_EQ(convert::xdmf_reference(h5.string(), (dir_ / "runs" / "v.xdmf").string()), "run.h5");
  // A folder reached through a symbolic link: the reference is from where the link points.
  fs::create_directory_symlink(dir_ / "views" / "deep", dir_ / "link");
  convert::write_xdmf_sidecar(h5.string(), (dir_ / "link" / "linked.xdmf").string());
  expect_references_resolve(dir_ / "views" / "deep" / "linked.xdmf", h5);
}

// --- Two small rheometers through the CLI ---------------------------------------------------

const char* kSmallApparatus = R"(scene:
  kind: rheometer
  count: 600
  container: {disk_radius: 0.005, cone_height: 0.007, radius: 0.022, height: 0.07}
  blade: {center_z: 0.014}
  prepare: {settle_time: 0.05, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.04},
            rest_time: 0.02, lid_settle_time: 0.04}
)";

// Runs `vibro dem` on `yaml`; returns its stderr.
std::string run_vibro(const fs::path& dir, const std::string& name, const std::string& yaml) {
  std::ofstream(dir / (name + ".yaml")) << yaml;
  const std::string cmd = std::string(VIBRO_BINARY) + " dem " + (dir / (name + ".yaml")).string() +
                          " --out " + (dir / (name + ".h5")).string() + " 2> " +
                          (dir / (name + ".err")).string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(dir / (name + ".err"));
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Every series has a unit, and every number of /summary and /parameters one in its `units`.
void expect_every_number_has_a_unit(const std::string& file) {
  std::vector<std::string> series = observable_names(file);
  ASSERT_FALSE(series.empty());
  for (const auto& name : series) {
    if (name == "snapshots") continue;
    EXPECT_FALSE(read_string_attributes(file, "/observables/" + name + "/value")["unit"].empty())
        << name;
  }
  if (has_object(file, "/observables/snapshots")) {
    for (const char* s : {"vane_angle", "vane_omega", "lid_z", "lid_velocity"}) {
      const std::string object = std::string("/observables/snapshots/") + s + "/value";
      if (has_object(file, object)) {
        EXPECT_FALSE(read_string_attributes(file, object)["unit"].empty()) << object;
      }
    }
  }
  for (const char* group : {"/summary", "/parameters"}) {
    const auto units = read_string_attributes(file, std::string(group) + "/units");
    const auto numbers = read_number_attributes(file, group);
    ASSERT_GT(numbers.size(), 10u) << group;
    for (const auto& [name, value] : numbers) {
      EXPECT_TRUE(units.count(name) && !units.at(name).empty()) << group << " " << name;
    }
  }
}

TEST_F(ViewingOutputTest, RheometerWithVaneAndGluedLid) {
  const std::string err =
      run_vibro(dir_, "vane",
                std::string(kSmallApparatus) +
                    "  lid: {count: 383}\ntime: {dt: 1.0e-5, transient: 0.001, measure: 0.002}\n"
                    "output: {every: 100, observe_every: 50, snapshots: [0.002, 0.003]}\n");
  EXPECT_NE(err.find("<Omega> = "), std::string::npos) << err;
  EXPECT_EQ(err.find("nan"), std::string::npos) << err;
  const std::string file = (dir_ / "vane.h5").string();
  expect_every_number_has_a_unit(file);
  // The trajectory holds every particle: 600 grains, the 4 x 10 vane, the glued lid.
  EXPECT_EQ(convert::trajectory_groups(file), (std::vector<std::string>{"grains", "lid", "vane"}));
  EXPECT_EQ(read_particle_property(file, "radius", "grains").size(), 600u);
  EXPECT_EQ(read_particle_property(file, "radius", "vane").size(), 40u);
  const auto lid_members = read_particle_integers(file, "species", "lid").size();
  EXPECT_EQ(static_cast<double>(lid_members),
            read_number_attributes(file, "/parameters").at("scene.lid.members"));
  EXPECT_EQ(frame_count(file, "position", "vane"), 4);  // steps 0, 100, 200, 300
  // The lid members' centres sit at the lid's z in every frame.
  const auto lid_z = read_observable_series(file, "lid_z");
  for (std::int64_t k = 0; k < 4; ++k) {
    const auto step = read_frame_steps(file, "position", "lid")[k];
    const auto at = std::find(lid_z.step.begin(), lid_z.step.end(), step) - lid_z.step.begin();
    for (const Vec3& x : read_frame(file, "position", k, "lid")) {
      EXPECT_EQ(x.z(), lid_z.value[at]);
    }
  }
  // The vane angle is in degrees in the series and in the snapshots: equal at equal steps.
  const auto angle = read_observable_series(file, "vane_angle");
  const auto snap = read_observable_series(file, "snapshots/vane_angle");
  ASSERT_EQ(snap.step.size(), 2u);
  for (std::size_t s = 0; s < snap.step.size(); ++s) {
    const auto at = std::find(angle.step.begin(), angle.step.end(), snap.step[s]);
    ASSERT_NE(at, angle.step.end());
    EXPECT_EQ(snap.value[s], angle.value[at - angle.step.begin()]);
  }
  EXPECT_NE(snap.value.back(), 0.0);  // the vane turned: the comparison is not 0 == 0
  EXPECT_EQ(read_string_attributes(file, "/observables/vane_angle/value").at("unit"), "deg");
  EXPECT_EQ(read_string_attributes(file, "/observables/snapshots/vane_angle/value").at("unit"),
            "deg");
  EXPECT_EQ(read_string_attributes(file, "/observables/vane_omega/value").at("unit"), "deg s-1");
  EXPECT_EQ(read_string_attributes(file, "/summary/units").at("eta"), "N m s deg-1");
  // The whole scene in one dump, trajectory and snapshots alike: types 1, 2, 3.
  for (const auto source : {convert::DumpSource::kTrajectory, convert::DumpSource::kSnapshots}) {
    const std::string dump = path("all.dump");
    convert::write_lammps_dump(file, dump, -1e300, 1e300, source);
    const auto frames = parse_dump(dump);
    ASSERT_FALSE(frames.empty());
    std::map<double, std::size_t> types;
    for (const auto& [id, row] : frames.back()) ++types[row[1]];
    EXPECT_EQ(types[1], 600u);
    EXPECT_EQ(types[2], 40u);
    EXPECT_EQ(types[3], lid_members);
  }
}

TEST_F(ViewingOutputTest, RheometerWithoutVanePrintsNoNan) {
  const std::string err =
      run_vibro(dir_, "plain",
                std::string(kSmallApparatus) +
                    "  vane: false\n  lid: {model: plate}\ntime: {dt: 1.0e-5, transient: 0.001, "
                    "measure: 0.002}\noutput: {every: 100, observe_every: 50}\n");
  EXPECT_EQ(err.find("nan"), std::string::npos) << err;
  EXPECT_EQ(err.find("Omega"), std::string::npos) << err;
  EXPECT_NE(err.find("K = "), std::string::npos) << err;
  EXPECT_NE(err.find("lid z = "), std::string::npos) << err;
  const std::string file = (dir_ / "plain.h5").string();
  expect_every_number_has_a_unit(file);
  // The plate lid is no particle: the trajectory holds the grains, the lid its z series.
  EXPECT_EQ(convert::trajectory_groups(file), (std::vector<std::string>{"grains"}));
  EXPECT_EQ(read_string_attributes(file, "/observables/lid_z/value").at("unit"), "m");
  EXPECT_FALSE(read_observable(file, "lid_z").empty());
}

// --- The container surface -------------------------------------------------------------------

// The seed's apparatus (docs/model.md, Apparatus): disk 10 mm, cone to 45 mm at 15 mm, wall to 100
// mm.
const convert::ContainerDimensions kSeed{0.010, 0.015, 0.045, 0.100};

// Which analytic wall a point lies on (0 disk, 1 cone, 2 cylinder), or -1. 1e-15 m: the
// vertices are r (cos, sin) at 45 mm, a few ulps of error.
int surface_of(const Vec3& x, const convert::ContainerDimensions& c) {
  const double r = std::hypot(x.x(), x.y());
  constexpr double tol = 1e-15;
  if (std::abs(x.z()) < tol && r <= c.disk_radius_m + tol) return 0;
  const double cone_r = c.disk_radius_m + (c.radius_m - c.disk_radius_m) * x.z() / c.cone_height_m;
  if (x.z() >= -tol && x.z() <= c.cone_height_m + tol && std::abs(r - cone_r) < 1e-12) return 1;
  if (std::abs(r - c.radius_m) < 1e-12 && x.z() >= c.cone_height_m - tol &&
      x.z() <= c.height_m + tol) {
    return 2;
  }
  return -1;
}

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

TEST(ContainerSurface, VerticesLieOnTheWallsAndTheAreaIsTheAnalyticOne) {
  const int segments = 360;
  const convert::SurfaceMesh mesh = container_mesh(kSeed, segments);
  ASSERT_EQ(mesh.triangles.size(), 5u * segments);  // fan + two triangles per facet, two bands
  for (const Vec3& x : mesh.points) EXPECT_GE(surface_of(x, kSeed), 0) << x.transpose();
  std::array<double, 3> area{};
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& [a, b, c] = mesh.triangles[t];
    area[mesh.part[t]] += triangle_area(mesh.points[a], mesh.points[b], mesh.points[c]);
    for (auto v : mesh.triangles[t]) {
      const int on = surface_of(mesh.points[v], kSeed);
      // A triangle's vertices lie on its own part (the rims belong to both neighbours).
      EXPECT_TRUE(on == mesh.part[t] || (v > 0 && v <= 2u * segments)) << t;
    }
  }
  const double pi = std::numbers::pi;
  const double slant = std::hypot(kSeed.radius_m - kSeed.disk_radius_m, kSeed.cone_height_m);
  const std::array<double, 3> exact = {
      pi * kSeed.disk_radius_m * kSeed.disk_radius_m,
      pi * (kSeed.disk_radius_m + kSeed.radius_m) * slant,
      2 * pi * kSeed.radius_m * (kSeed.height_m - kSeed.cone_height_m)};
  // Inscribed chords: the area falls short by the factor sin(h)/h, h = 2 pi / segments, for
  // the disk, and by about h^2/24 for the bands; the deficit must be that small and no larger.
  const double h = 2 * pi / segments;
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(area[k], exact[k]) << k;
    EXPECT_GT(area[k], exact[k] * (1 - h * h / 6)) << k;
  }
  EXPECT_NEAR(area[0], exact[0] * std::sin(h) / h, 1e-12 * exact[0]);
}

TEST_F(ViewingOutputTest, ContainerSurfaceFilesHoldTheMesh) {
  const convert::SurfaceMesh mesh = container_mesh(kSeed, 12);
  convert::write_surface(mesh, path("c.vtk"));
  write_surface(mesh, path("c.stl"));
  EXPECT_THROW(write_surface(mesh, path("c.obj")), InputError);
  // VTK: the points as written, then 3-vertex polygons and the part of each.
  std::ifstream vtk(path("c.vtk"));
  std::string word;
  std::size_t n = 0;
  while (vtk >> word && word != "POINTS") {
  }
  vtk >> n >> word;
  ASSERT_EQ(n, mesh.points.size());
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 x;
    vtk >> x.x() >> x.y() >> x.z();
    EXPECT_EQ(x, mesh.points[i]);
  }
  std::size_t polygons = 0, size = 0;
  vtk >> word >> polygons >> size;
  EXPECT_EQ(word, "POLYGONS");
  EXPECT_EQ(polygons, mesh.triangles.size());
  EXPECT_EQ(size, 4 * polygons);
  // STL: one facet per triangle, each vertex one of the mesh's points.
  std::ifstream stl(path("c.stl"));
  std::size_t facets = 0, vertices = 0;
  std::string line;
  while (std::getline(stl, line)) {
    if (line.find("facet normal") != std::string::npos) ++facets;
    if (line.find("vertex") != std::string::npos) {
      std::istringstream in(line);
      Vec3 x;
      in >> word >> x.x() >> x.y() >> x.z();
      EXPECT_GE(surface_of(x, kSeed), 0);
      ++vertices;
    }
  }
  EXPECT_EQ(facets, mesh.triangles.size());
  EXPECT_EQ(vertices, 3 * facets);
  // A run that is not a rheometer has no container to draw.
  write_split_run(path("run.h5"));
  EXPECT_THROW(convert::container_of_run(path("run.h5")), InputError);
}

}  // namespace
}  // namespace vibro::io
