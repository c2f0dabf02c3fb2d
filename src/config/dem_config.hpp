#pragma once
// The DEM run configuration, resolved from YAML with every default filled in (SI units).
// Top-level keys: scene, material, time, gravity, drive, neighbor, output, seed.
#include <cstdint>
#include <string>
#include <vector>

#include "config/scene_kinds.hpp"
#include "contact/material.hpp"
#include "core/vec3.hpp"
#include "geometry/wall.hpp"
#include "motion/drive.hpp"
#include "state/particle_spec.hpp"

namespace vibro::config {

// Bounds on what a config may ask for, refused at parse time with the bound in the message.
// 1e10 steps: the paper's longest run is 4.6e6 steps (46 s at 1e-5 s); 1e10 steps of even a
// single grain take hours, so a larger count is a typo or an overflow, never a plan.
inline constexpr std::int64_t kMaxRunSteps = 10'000'000'000;
// Grains of one scene: 3,800 times the seed's 2600; the insertion grid is O(count).
inline constexpr std::int64_t kMaxGrains = 10'000'000;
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

// scene.kind: rheometer — the seed's vane rheometer (docs/model.md, Apparatus). Every dimension
// is a config key; the defaults are docs/model.md's (several of them assumed there).
struct RheometerSpec {
  // Drive of the measuring run dz = A sin(2 pi f t) and the confining pressure p = M g / (pi R^2).
  double amplitude_m = 0.0;
  double frequency_hz = 100.0;
  double pressure_pa = 92.0;
  bool vane = true;
  // spheres | plate (a flat frictional plate, bodies/plate_lid.hpp) | none (the run has no
  // lid; a packing is still prepared under the sphere lid, as the protocol says)
  LidModel lid_model = LidModel::kSpheres;
  std::string packing_path;       // read a packing instead of pouring one
  std::string save_packing_path;  // write the prepared packing here (CSV + .yaml sidecar)

  // Grains.
  std::int64_t count = 2600;
  double radius_m = 0.002;
  double density_kg_m3 = 8057.0;
  // Container: flat disk at z = 0, cone from the disk's rim to the cylinder, cylinder above.
  double disk_radius_m = 0.010;
  double cone_height_m = 0.015;  // z of the cone-cylinder junction
  double container_radius_m = 0.045;
  double container_height_m = 0.100;
  bool wall_friction = true;  // false: the container walls push only along their normal
  // Vane: n_long x n_high spheres (radius = grain radius unless set), centre spacing, centre z.
  int vane_long = 10;
  int vane_high = 4;
  double vane_radius_m = 0.002;
  double vane_spacing_m = 0.003;
  double vane_center_z_m = 0.020;
  double vane_density_kg_m3 = 8057.0;
  double torque_n_m = 0.006;
  // Lid: spheres on a square lattice within R - r, the count as close as possible to lid_count.
  int lid_count = 1773;
  double lid_radius_m = 0.002;
  double lid_gap_m = 0.0002;  // clearance between the highest grain and the lid at the drop
  // Preparation: pour (shaken: the container shakes with pour_shake_* from the pour's start,
  // for a whole number of periods >= pour_shake_duration at full amplitude, then over
  // pour_shake_taper the amplitude steps down linearly to zero, one step a period), settle
  // (walls at rest), compact by strong shaking, rest, lid drop and settle.
  // pour_shake_duration = 0 and pour_shake_taper = 0 skip the shaken pour.
  // Insertion before the pour (scene.prepare.insertion): false (kind: random, the default) is
  // random sequential insertion above the funnel; true (kind: lattice) puts the grains on the
  // nodes of a simple cubic lattice of spacing lattice_spacing_m above the funnel, lowest layer
  // first and each layer from the axis outwards (what LAMMPS `lattice sc` + `create_atoms` give).
  bool lattice_insertion = false;
  double lattice_spacing_m = 0.0042;
  double pour_shake_amplitude_m = 0.0;
  double pour_shake_frequency_hz = 50.0;
  double pour_shake_duration_s = 0.0;
  double pour_shake_taper_s = 0.0;
  double settle_time_s = 0.3;
  double compact_amplitude_m = 3.0e-4;
  double compact_frequency_hz = 50.0;
  double compact_time_s = 0.2;
  double rest_time_s = 0.1;
  double lid_settle_time_s = 0.15;
  // Measuring run.
  double transient_s = 13.0;  // t0
  double measure_s = 33.0;    // T
};

// time.adaptive: the adaptive measuring window (docs/statistics.md, "Adaptive windows"). The
// run stops at the first check that every target passes, at the latest at cap_s, which replaces
// a fixed run length (time.transient + time.measure, time.steps or time.duration). Times are
// seconds of simulated time from t = 0, the drive switched on; the defaults are the rule's.
struct AdaptiveWindowSpec {
  bool enabled = false;
  double min_time_s = 2.0;
  double check_every_s = 1.0;
  double cap_s = 46.0;  // the seed's 13 + 33 s
  double min_n_eff = 50.0;
  double max_transient_fraction = 0.5;
  // The targets' relative standard errors |s.e. / mean| (0: not a target): K, the granular
  // temperature in the lab frame, and omega, the vane's rate (none in a scene without a vane).
  double target_k = 0.05;
  double target_omega = 0.10;
};

struct DemConfig {
  SceneKind kind = SceneKind::kParticles;
  std::vector<ParticleSpec> particles;
  std::string particles_path;  // scene.particles_file, resolved (empty: an inline list)
  std::vector<Wall> walls;
  ShakenBoxSpec box;
  RheometerSpec rheo;
  // Allowed initial overlap / smaller radius (particles scene); a bed settled under gravity has
  // overlaps of a few 1e-3.
  double overlap_tolerance = 0.02;

  Material material;
  Drive drive;
  Vec3 gravity{0.0, 0.0, -9.81};
  double dt_s = 1e-5;
  std::int64_t steps = 0;
  double max_impact_velocity_m_s = 1.0;  // for the time-step check
  AdaptiveWindowSpec adaptive;           // off unless time.adaptive is given; then steps = cap

  double skin_m = 1e-3;
  double prune_margin_m = 0.0;  // neighbor.prune_margin; 0: automatic (prune_margin_for(dt))
  double max_overlap_ratio = 0.5;

  std::int64_t output_every = 1000;  // trajectory frames
  std::int64_t observe_every = 100;  // scalar series
  bool track_energy = true;
  bool write_trajectory = true;
  // output.snapshots: times [s] of the measuring run (increasing, in (0, steps dt]) and the
  // steps nearest to them, where full frames of every particle are written.
  std::vector<double> snapshot_times_s;
  std::vector<std::int64_t> snapshot_steps;

  std::uint64_t seed = 1;
  std::string yaml_text;  // the config as given
};

// Parses and validates; `base_dir` resolves relative file paths (particles_file).
DemConfig parse_dem_config(const std::string& yaml_text, const std::string& base_dir);
DemConfig load_dem_config(const std::string& path);

}  // namespace vibro::config
