#pragma once
// Reads a reduced LAMMPS trajectory (reference/lammps/<case>/trajectory.csv: step,time,id,x,y,z,
// vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz) and replays the same case in vibro, reporting the
// largest deviation of each quantity relative to that quantity's largest magnitude in the
// reference (so a quantity that passes through zero is not judged by its smallest values).
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "config/dem_config.hpp"
#include "scenes/scene_builder.hpp"

namespace vibro::testing {

struct ReferenceRow {
  std::int64_t step = 0;
  std::int64_t id = 0;
  std::array<double, 15> q{};  // x y z vx vy vz wx wy wz fx fy fz tx ty tz
};

inline std::vector<ReferenceRow> read_reference_trajectory(const std::string& path) {
  std::ifstream in(path);
  std::vector<ReferenceRow> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    ReferenceRow r;
    r.step = static_cast<std::int64_t>(v[0]);
    r.id = static_cast<std::int64_t>(v[2]);
    for (int k = 0; k < 15; ++k) r.q[k] = v[3 + k];
    rows.push_back(r);
  }
  return rows;
}

// Largest relative deviation per quantity group: position, velocity, spin, force, torque.
struct Deviation {
  std::array<double, 5> rel{};  // x, v, omega, f, torque
  std::int64_t compared_rows = 0;
  double worst() const {
    double w = 0;
    for (double r : rel) w = std::max(w, r);
    return w;
  }
};

inline Deviation replay_against_reference(const config::DemConfig& cfg,
                                          const std::string& trajectory_path) {
  auto sim = scenes::build_scene(cfg);
  const auto rows = read_reference_trajectory(trajectory_path);
  std::array<double, 5> scale{};
  for (const auto& r : rows) {
    for (int g = 0; g < 5; ++g) {
      for (int d = 0; d < 3; ++d) scale[g] = std::max(scale[g], std::fabs(r.q[3 * g + d]));
    }
  }
  std::map<std::int64_t, std::size_t> index_of;
  const ParticleState& p = sim->particles();
  for (std::size_t i = 0; i < p.size(); ++i) index_of[p.id[i]] = i;

  Deviation dev;
  std::array<double, 5> max_abs{};
  for (const auto& r : rows) {
    while (sim->step_count() < r.step) sim->step();
    const std::size_t i = index_of.at(r.id);
    const Vec3* mine[5] = {&p.x[i], &p.v[i], &p.omega[i], &p.f[i], &p.torque[i]};
    for (int g = 0; g < 5; ++g) {
      for (int d = 0; d < 3; ++d) {
        max_abs[g] = std::max(max_abs[g], std::fabs((*mine[g])[d] - r.q[3 * g + d]));
      }
    }
    ++dev.compared_rows;
  }
  for (int g = 0; g < 5; ++g) dev.rel[g] = scale[g] > 0 ? max_abs[g] / scale[g] : max_abs[g];
  return dev;
}

inline Deviation replay_against_reference(const std::string& config_path,
                                          const std::string& trajectory_path) {
  return replay_against_reference(config::load_dem_config(config_path), trajectory_path);
}

}  // namespace vibro::testing
