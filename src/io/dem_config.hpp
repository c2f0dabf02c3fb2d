#pragma once
// The DEM run configuration, resolved from YAML with every default filled in (SI units).
// Top-level keys: scene, material, time, gravity, drive, neighbor, output, seed.
#include <cstdint>
#include <string>
#include <vector>

#include "contact/material.hpp"
#include "core/vec3.hpp"
#include "geometry/wall.hpp"
#include "motion/drive.hpp"

namespace vibro::io {

struct ParticleSpec {
  std::int64_t id = 0;
  Vec3 x, v, omega;
  double radius_m = 0.0;
  double density_kg_m3 = 0.0;
};

// scene.kind: shaken_box — grains inserted at random, settled, then shaken.
struct ShakenBoxSpec {
  std::int64_t count = 0;
  double radius_m = 0.002;
  double density_kg_m3 = 8057.0;
  // Insertion region: a vertical cylinder of `insert_radius` about (insert_cx, insert_cy).
  double insert_cx = 0.0, insert_cy = 0.0, insert_radius_m = 0.0;
  double insert_zmin_m = 0.0, insert_zmax_m = 0.0;
  double settle_time_s = 0.2;
};

struct DemConfig {
  std::string kind;  // particles | shaken_box
  std::vector<ParticleSpec> particles;
  std::vector<Wall> walls;
  ShakenBoxSpec box;
  // Allowed initial overlap / smaller radius (particles scene); a bed settled under gravity has
  // overlaps of a few 1e-3.
  double overlap_tolerance = 0.02;

  Material material;
  Drive drive;
  Vec3 gravity{0.0, 0.0, -9.81};
  double dt_s = 1e-5;
  std::int64_t steps = 0;
  double max_impact_velocity_m_s = 1.0;  // for the time-step check

  double skin_m = 1e-3;
  double max_overlap_ratio = 0.5;

  std::int64_t output_every = 1000;     // trajectory frames
  std::int64_t observe_every = 100;     // scalar series
  bool track_energy = true;
  bool write_trajectory = true;

  std::uint64_t seed = 1;
  std::string yaml_text;  // the config as given
};

// Parses and validates; `base_dir` resolves relative file paths (particles_file).
DemConfig parse_dem_config(const std::string& yaml_text, const std::string& base_dir);
DemConfig load_dem_config(const std::string& path);

}  // namespace vibro::io
