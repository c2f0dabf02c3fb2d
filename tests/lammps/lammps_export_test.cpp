// `vibro lammps-export` against a live LAMMPS run (ctest label `lammps`): the exported scene,
// run by Debian's `lmp`, must reproduce vibro run in-process from the same config.
//   Particles: ten grains on a moving floor plane, cone and cylinder (and two colliding in the
//   air), drive with backward-difference wall velocity: trajectories agree to round-off.
//   Rheometer: a small container poured by vibro, vane under torque and lid on the bed, driven:
//   vane omega and lid z over the first 100 steps agree to what fix rigid's different body
//   integration allows (measured, see below).
#include "convert/lammps_export.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "config/dem_config.hpp"
#include "core/errors.hpp"
#include "scenes/rheometer.hpp"
#include "scenes/scene_builder.hpp"

namespace fs = std::filesystem;

namespace vibro {
namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vibro_lammps_export_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void run_lmp(const fs::path& dir, const std::string& vars) {
  const std::string cmd = "cd '" + dir.string() + "' && OMPI_MCA_btl=self lmp -in in.lmp -log " +
                          "log.lammps -screen none " + vars + " > lmp.out 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "lmp failed; see " << dir / "log.lammps";
}

// traj.dump frames: step -> rows (id x y z vx vy vz wx wy wz), sorted by id.
std::map<long, std::vector<std::vector<double>>> read_dump(const fs::path& path) {
  std::map<long, std::vector<std::vector<double>>> frames;
  std::ifstream in(path);
  std::string line;
  long step = -1;
  int n = 0;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      std::getline(in, line);
      step = std::stol(line);
    } else if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      std::getline(in, line);
      n = std::stoi(line);
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      auto& rows = frames[step];
      for (int k = 0; k < n && std::getline(in, line); ++k) {
        std::istringstream s(line);
        std::vector<double> row(10);
        for (double& v : row) s >> v;
        rows.push_back(row);
      }
    }
  }
  return frames;
}

// observables.txt: step -> values.
std::map<long, std::vector<double>> read_observables(const fs::path& path) {
  std::map<long, std::vector<double>> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    long step;
    s >> step;
    std::vector<double> v;
    double x;
    while (s >> x) v.push_back(x);
    out[step] = v;
  }
  return out;
}

const char* kParticles = R"(scene:
  kind: particles
  particles:
PARTICLES  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true}
    - {type: cone, axis: z, r_bottom: 0.010, r_top: 0.045, z_bottom: 0.0, z_top: 0.015, moving: true}
    - {type: cylinder, axis: z, radius: 0.045, zmin: 0.015, zmax: 0.1, moving: true}
material: {kn: 6.1e7, kt: 7.0e7, gamma_n: 2.9e7, gamma_t: 2.3e5, mu: 0.5, tangential_damping: true}
time: {dt: 1.0e-5, steps: 400}
gravity: [0, 0, -9.81]
drive: {amplitude: 1.0e-4, frequency: 100, velocity: backward_difference}
neighbor: {skin: 0.001}
output: {every: 100, observe_every: 50}
seed: 1
)";

// Grains resting on the floor (two touching), on the cone's slanted face, against the
// cylinder, and a pair colliding in the air; each just touching its wall (2 um overlap).
std::string particles_yaml() {
  const double r = 0.002, d = r - 2e-6;
  std::ostringstream s;
  s.precision(17);
  auto add = [&](double x, double y, double z, double vx, double vy, double vz, double wx,
                 double wy, double wz) {
    s << "    - {x: [" << x << ", " << y << ", " << z << "], v: [" << vx << ", " << vy << ", " << vz
      << "], omega: [" << wx << ", " << wy << ", " << wz << "], radius: 0.002, density: 8057.0}\n";
  };
  add(0, 0, d, 0.01, 0, 0, 0, 0, 5);
  add(2 * r - 3e-6, 0, d, -0.01, 0.005, 0, 1, 0, 0);
  add(-0.003, 0.004, d + 0.0005, 0, 0, -0.05, 0, 0, 0);
  const double h = std::hypot(15.0, 35.0), nr = -15.0 / h, nz = 35.0 / h;
  for (auto [phi, rw] : {std::pair{0.5, 0.0275}, {2.0, 0.02}, {3.5, 0.035}}) {
    const double zw = (rw - 0.01) * 15.0 / 35.0, rc = rw + d * nr, zc = zw + d * nz;
    add(rc * std::cos(phi), rc * std::sin(phi), zc, 0.02 * std::sin(phi), -0.02 * std::cos(phi),
        -0.01, 3, -2, 1);
  }
  for (auto [phi, z] : {std::pair{1.0, 0.03}, {4.0, 0.05}}) {
    const double rc = 0.045 - d;
    add(rc * std::cos(phi), rc * std::sin(phi), z, 0.03 * std::cos(phi), 0.03 * std::sin(phi), 0, 0,
        0, 10);
  }
  add(0, 0, 0.04, 0, 0, -0.1, 0, 0, 0);
  add(0.0005, 0, 0.04 - 2 * r + 1e-6, 0, 0, 0.1, 0, 2, 0);
  std::string y = kParticles;
  y.replace(y.find("PARTICLES"), 9, s.str());
  return y;
}

TEST(LammpsExport, ParticlesSceneMatchesLammpsToRoundOff) {
  const fs::path dir = scratch("particles");
  const config::DemConfig c = config::parse_dem_config(particles_yaml(), dir.string());
  auto sim = scenes::build_scene(c);
  convert::write_lammps_export(c, *sim, (dir / "lmp").string());
  run_lmp(dir / "lmp", "-var dump_every 50");
  const auto frames = read_dump(dir / "lmp" / "traj.dump");
  ASSERT_EQ(frames.size(), 9u);
  double worst_x = 0.0, worst_v = 0.0, worst_w = 0.0;
  for (const auto& [step, rows] : frames) {
    while (sim->step_count() < step) sim->step();
    const ParticleState& p = sim->particles();
    ASSERT_EQ(rows.size(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_EQ(static_cast<std::size_t>(rows[i][0]), i + 1);
      for (int q = 0; q < 3; ++q) {
        worst_x = std::max(worst_x, std::fabs(rows[i][1 + q] - p.x[i][q]));
        worst_v = std::max(worst_v, std::fabs(rows[i][4 + q] - p.v[i][q]));
        worst_w = std::max(worst_w, std::fabs(rows[i][7 + q] - p.omega[i][q]));
      }
    }
  }
  std::cout << "particles: worst |dx| " << worst_x << " m, |dv| " << worst_v << " m/s, |dw| "
            << worst_w << " rad/s over 400 steps\n";
  // Same law, same order of operations; what differs is the order of a few sums (LAMMPS adds
  // each wall fix's force to the pair force in turn, vibro sums the walls first) and the mass
  // from density (1 ulp). Over 400 smooth steps of contacts that are not chaotic yet this stays
  // at a few 1e-16 relative: positions ~1e-2 m -> 1e-15 m; velocities ~0.1 m/s -> 1e-13 m/s;
  // spins ~10 rad/s, multiplied by stiff contact torques -> 1e-10 rad/s. Bounds with margin:
  EXPECT_LT(worst_x, 1e-13);
  EXPECT_LT(worst_v, 1e-10);
  EXPECT_LT(worst_w, 1e-7);
  fs::remove_all(dir);
}

// A small rheometer (R = 15 mm, 300 grains, 4 x 4 vane, 40-sphere lid) poured by vibro in
// ~0.3 s of simulated time; then 100 driven steps with the torque on.
const char* kRheometer = R"(scene:
  kind: rheometer
  amplitude: 5.8e-5
  frequency: 100
  pressure: 92
  torque: 0.0005
  count: 300
  container: {disk_radius: 0.005, cone_height: 0.005, radius: 0.015, height: 0.1}
  blade: {long: 4, high: 4, center_z: 0.010}
  lid: {model: spheres, count: 40}
  prepare: {settle_time: 0.2, compact: {amplitude: 1.0e-4, frequency: 50, time: 0.04},
            rest_time: 0.03, lid_settle_time: 0.03}
time: {dt: 1.0e-5, transient: 0.0005, measure: 0.0005}
gravity: [0, 0, -9.81]
drive: {velocity: backward_difference}
neighbor: {skin: 0.001}
output: {every: 100, observe_every: 1}
seed: 3
)";

// The exported rheometer (fix rigid vane and lid, addforce torque, region walls) against vibro's
// 1-DOF bodies over the first 100 steps of a run from the same state.
TEST(LammpsExport, RheometerVaneAndLidAgreeOverFirstSteps) {
  const fs::path dir = scratch("rheometer");
  const config::DemConfig c = config::parse_dem_config(kRheometer, dir.string());
  auto sim = scenes::build_scene(c);
  const auto vane = scenes::find_vane(*sim);
  const auto lid = scenes::find_lid(*sim);
  ASSERT_TRUE(vane && lid);
  convert::write_lammps_export(c, *sim, (dir / "lmp").string());
  run_lmp(dir / "lmp", "-var steps 100");
  const auto obs = read_observables(dir / "lmp" / "observables.txt");
  ASSERT_EQ(obs.size(), 101u);
  double worst_omega = 0.0, worst_z = 0.0, omega_scale = 0.0, dz_scale = 0.0;
  const double z0 = lid->z();
  for (const auto& [step, v] : obs) {
    while (sim->step_count() < step) sim->step();
    ASSERT_EQ(v.size(), 3u);
    worst_omega = std::max(worst_omega, std::fabs(v[0] - vane->angular_velocity()));
    worst_z = std::max(worst_z, std::fabs(v[1] - lid->z()));
    omega_scale = std::max(omega_scale, std::fabs(vane->angular_velocity()));
    dz_scale = std::max(dz_scale, std::fabs(lid->z() - z0));
  }
  std::cout << "rheometer, 100 steps: |d omega| " << worst_omega << " rad/s (max |omega| "
            << omega_scale << "), |d lid z| " << worst_z << " m (max lid displacement " << dz_scale
            << " m)\n";
  // Measured: |d omega| 1.3e-11 of |omega| ~ 1 rad/s, |d lid z| 3.5e-17 m. fix rigid updates
  // its bodies with its own (quaternion) formulas, which for a pure rotation about z or a pure
  // z translation agree with vibro's 1-DOF Verlet up to round-off, amplified by the stiff
  // contacts over 100 steps; 1e-8 relative leaves 1000x margin and still catches any
  // difference of physics (a wrong inertia or torque changes omega at the 1e-3 level).
  EXPECT_LT(worst_omega, 1e-8 * omega_scale);
  EXPECT_LT(worst_z, 1e-8 * dz_scale);
  fs::remove_all(dir);
}

TEST(LammpsExport, UnexportableWallIsRefusedAndNothingWritten) {
  const fs::path dir = scratch("bad");
  std::string y = particles_yaml();
  y.replace(y.find("    - {type: cone"), 0,
            "    - {type: disk, center: [0, 0, 0.05], radius: 0.01, normal: [0, 0, -1]}\n");
  const config::DemConfig c = config::parse_dem_config(y, dir.string());
  auto sim = scenes::build_scene(c);
  try {
    convert::write_lammps_export(c, *sim, (dir / "out").string());
    FAIL() << "a free-standing disk was exported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.walls[1]"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_FALSE(fs::exists(dir / "out.partial"));
  // An existing non-empty directory is refused too.
  fs::create_directories(dir / "full");
  std::ofstream(dir / "full" / "x") << "x";
  const config::DemConfig good = config::parse_dem_config(particles_yaml(), dir.string());
  auto sim2 = scenes::build_scene(good);
  EXPECT_THROW(convert::write_lammps_export(good, *sim2, (dir / "full").string()), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vibro
