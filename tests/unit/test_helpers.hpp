#pragma once
// Small builders shared by the DEM unit tests: grain masses, two-grain impacts, temp files.
#include <unistd.h>

#include <Eigen/Geometry>  // cross products
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>

#include "contact/material.hpp"
#include "engine/simulation.hpp"
#include "geometry/wall.hpp"

namespace vibro::test {

// The default grain (docs/model.md): r = 2 mm, steel (8057 kg/m^3).
inline constexpr double kRadius = 0.002;
inline constexpr double kDensity = 8057.0;

inline double sphere_mass(double radius, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

// Builds a wall member by member (brace-initialising Wall from a temporary shape trips GCC's
// -Wmaybe-uninitialized inside std::variant).
inline Wall make_wall(const WallShape& shape, const std::string& name, bool moving = false) {
  Wall w;
  w.shape = shape;
  w.moving = moving;
  w.name = name;
  return w;
}

// Material without any dissipation: no normal or tangential damping, no friction.
inline Material elastic_material() {
  Material m;
  m.gamma_n = 0.0;
  m.gamma_t = 0.0;
  m.mu = 0.0;
  return m;
}

// Two default grains on the x axis, `gap` apart (surface to surface), approaching head-on at
// relative speed `v_rel` (each at v_rel / 2), no gravity, no walls.
inline SimulationSetup head_on_setup(double v_rel, double gap, const Material& mat, double dt) {
  SimulationSetup s;
  const double m = sphere_mass(kRadius, kDensity);
  const double half = kRadius + 0.5 * gap;
  s.particles.add(1, Vec3(-half, 0, 0), Vec3(0.5 * v_rel, 0, 0), Vec3::Zero(), kRadius, m);
  s.particles.add(2, Vec3(half, 0, 0), Vec3(-0.5 * v_rel, 0, 0), Vec3::Zero(), kRadius, m);
  s.material = mat;
  s.gravity = Vec3::Zero();
  s.dt_s = dt;
  return s;
}

struct ImpactResult {
  double v_rel_after = 0.0;                // relative speed of separation (positive = apart) [m/s]
  double contact_time = 0.0;               // time with overlap > 0 [s]
  double ke_before = 0.0, ke_after = 0.0;  // total kinetic energy [J]
  double max_abs_energy_error = 0.0;       // max |KE + U_el - E0| over the run [J]
};

// Runs the head-on impact until the grains have separated and moved apart by the initial gap.
// `gap` (surface to surface at t = 0) sets where the contact starts relative to the step grid.
inline ImpactResult run_head_on(double v_rel, const Material& mat, double dt, double gap = 1e-5) {
  Simulation sim(head_on_setup(v_rel, gap, mat, dt));
  sim.setup();
  ImpactResult r;
  r.ke_before = sim.kinetic_energy_translational() + sim.kinetic_energy_rotational();
  const double e0 = r.ke_before + sim.elastic_energy();
  std::int64_t touching_steps = 0;
  bool separated = false;
  for (int k = 0; k < 10'000'000 && !separated; ++k) {
    sim.step();
    const auto& p = sim.particles();
    const double dist = (p.x[1] - p.x[0]).norm();
    if (dist < 2.0 * kRadius) ++touching_steps;
    separated = touching_steps > 0 && dist > 2.0 * kRadius + gap;
    const double e =
        sim.kinetic_energy_translational() + sim.kinetic_energy_rotational() + sim.elastic_energy();
    r.max_abs_energy_error = std::max(r.max_abs_energy_error, std::fabs(e - e0));
  }
  const auto& p = sim.particles();
  r.v_rel_after = p.v[1].x() - p.v[0].x();
  r.contact_time = static_cast<double>(touching_steps) * dt;
  r.ke_after = sim.kinetic_energy_translational() + sim.kinetic_energy_rotational();
  return r;
}

// A fresh temporary directory, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = std::filesystem::temp_directory_path() /
            ("vibro_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string str() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

}  // namespace vibro::test
