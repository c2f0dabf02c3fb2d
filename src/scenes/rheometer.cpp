#include "scenes/rheometer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "bodies/plate_lid.hpp"
#include "bodies/vertical_slider.hpp"
#include "core/errors.hpp"
#include "scenes/insertion_bound.hpp"
#include "scenes/rheometer_packing.hpp"

namespace vibro::scenes {

namespace {

Wall make_wall(const WallShape& shape, const std::string& name) {
  Wall w;
  w.shape = shape;
  w.moving = true;  // the whole container follows the drive
  w.name = name;
  return w;
}

// Random sequential insertion of the grains above the funnel (z from cone_height + r to
// height - r, within R - r of the axis), rejecting overlaps with grains and vane members.
ParticleState pour_positions(const config::RheometerSpec& r, std::uint64_t seed,
                             const std::vector<Vec3>& obstacles, double obstacle_radius) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double a = r.radius_m;
  const double rho_max = r.container_radius_m - a;
  const double z_lo = r.cone_height_m + a, z_hi = r.container_height_m - a;
  if (!(z_hi > z_lo)) {
    throw InputError(
        "config key 'scene.container.height' leaves no room to pour the grains "
        "above the funnel");
  }
  const double h = r.container_height_m - r.cone_height_m;
  std::ostringstream region;
  region << "above the funnel (radius " << r.container_radius_m << " m, z from " << r.cone_height_m
         << " to " << r.container_height_m << " m)";
  check_insertion_fraction("scene.count", r.count, a,
                           std::numbers::pi * r.container_radius_m * r.container_radius_m * h,
                           region.str(), "raise scene.container.height or lower scene.count");
  const double cell = 2.0 * a;
  const InsertionGrid g = insertion_grid("scene.container", 2.0 * r.container_radius_m, z_hi - z_lo,
                                         cell, region.str());
  const int nxy = g.nxy;
  const int nz = g.nz;
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(nxy) * nxy * nz);
  auto index = [&](const Vec3& q, int dx, int dy, int dz) {
    const int ix = static_cast<int>((q.x() + r.container_radius_m) / cell) + 1 + dx;
    const int iy = static_cast<int>((q.y() + r.container_radius_m) / cell) + 1 + dy;
    const int iz = static_cast<int>((q.z() - z_lo) / cell) + 1 + dz;
    return (static_cast<std::size_t>(iz) * nxy + iy) * nxy + ix;
  };
  const double min_obstacle_sq = (a + obstacle_radius) * (a + obstacle_radius);
  ParticleState p;
  const double m = sphere_mass(a, r.density_kg_m3);
  const std::int64_t max_attempts = 2000 * r.count + 100000;
  for (std::int64_t attempt = 0; static_cast<std::int64_t>(p.size()) < r.count; ++attempt) {
    if (attempt > max_attempts) {
      std::ostringstream s;
      s << "config key 'scene.count' is " << r.count << ": only " << p.size()
        << " grains fit without overlap above the funnel (z from " << z_lo << " to " << z_hi
        << " m); raise scene.container.height";
      throw InputError(s.str());
    }
    const double rho = rho_max * std::sqrt(u(rng));
    const double phi = 2.0 * std::numbers::pi * u(rng);
    const Vec3 q(rho * std::cos(phi), rho * std::sin(phi), z_lo + (z_hi - z_lo) * u(rng));
    bool free = true;
    for (const Vec3& o : obstacles) {
      if ((o - q).squaredNorm() < min_obstacle_sq) {
        free = false;
        break;
      }
    }
    for (int dz = -1; dz <= 1 && free; ++dz)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dx = -1; dx <= 1 && free; ++dx)
          for (int j : grid[index(q, dx, dy, dz)]) {
            if ((p.x[j] - q).squaredNorm() < 4.0 * a * a) {
              free = false;
              break;
            }
          }
    if (!free) continue;
    grid[index(q, 0, 0, 0)].push_back(static_cast<int>(p.size()));
    p.add(static_cast<std::int64_t>(p.size()) + 1, q, Vec3::Zero(), Vec3::Zero(), a, m);
  }
  return p;
}

// The grains on the nodes of a simple cubic lattice of spacing s (scene.prepare.insertion:
// {kind: lattice}; LAMMPS `lattice sc` + `create_atoms`): nodes (i s, j s, z_lo + k s) with
// z_lo = cone_height + r, within R - r of the axis and below height - r, none within r + r_vane
// of a vane member. They are filled lowest layer first, each layer from the axis outwards (by
// i^2 + j^2, then by angle), so a partly filled top layer is a centred disc. No randomness: every
// seed gives the same bed.
ParticleState lattice_positions(const config::RheometerSpec& r, const std::vector<Vec3>& obstacles,
                                double obstacle_radius) {
  const double a = r.radius_m, s = r.lattice_spacing_m;
  const double rho_max = r.container_radius_m - a;
  const double z_lo = r.cone_height_m + a, z_hi = r.container_height_m - a;
  const int n_xy = static_cast<int>(std::floor(rho_max / s));
  const int n_z = z_hi >= z_lo ? static_cast<int>(std::floor((z_hi - z_lo) / s)) + 1 : 0;
  struct Node {
    int k;
    long long rho_sq;
    double angle;
    Vec3 q;
  };
  std::vector<Node> nodes;
  const double min_obstacle_sq = (a + obstacle_radius) * (a + obstacle_radius);
  for (int k = 0; k < n_z; ++k) {
    for (int j = -n_xy; j <= n_xy; ++j) {
      for (int i = -n_xy; i <= n_xy; ++i) {
        const Vec3 q(i * s, j * s, z_lo + k * s);
        if (std::hypot(q.x(), q.y()) > rho_max) continue;
        const bool blocked = std::any_of(obstacles.begin(), obstacles.end(), [&](const Vec3& o) {
          return (o - q).squaredNorm() < min_obstacle_sq;
        });
        if (blocked) continue;
        nodes.push_back({k, static_cast<long long>(i) * i + static_cast<long long>(j) * j,
                         std::atan2(static_cast<double>(j), static_cast<double>(i)), q});
      }
    }
  }
  if (static_cast<std::int64_t>(nodes.size()) < r.count) {
    std::ostringstream msg;
    msg << "config key 'scene.prepare.insertion.spacing' is " << s << " m: the simple cubic "
        << "lattice above the funnel (z from " << z_lo << " to " << z_hi << " m, within " << rho_max
        << " m of the axis, outside the vane) has " << nodes.size()
        << " nodes for scene.count = " << r.count << "; lower the spacing or raise "
        << "scene.container.height";
    throw InputError(msg.str());
  }
  std::stable_sort(nodes.begin(), nodes.end(), [](const Node& x, const Node& y) {
    if (x.k != y.k) return x.k < y.k;
    if (x.rho_sq != y.rho_sq) return x.rho_sq < y.rho_sq;
    return x.angle < y.angle;
  });
  ParticleState p;
  const double m = sphere_mass(a, r.density_kg_m3);
  for (std::int64_t n = 0; n < r.count; ++n) {
    p.add(n + 1, nodes[static_cast<std::size_t>(n)].q, Vec3::Zero(), Vec3::Zero(), a, m);
  }
  return p;
}

// The bodies of one phase, appended after the grains in the particle arrays.
struct Bodies {
  std::shared_ptr<AxisRotor> vane;
  std::shared_ptr<Lid> lid;
};

std::shared_ptr<AxisRotor> add_vane(const config::RheometerSpec& r, ParticleState& p,
                                    double angle_rad) {
  const auto offsets = AxisRotor::blade_offsets(r.vane_long, r.vane_high, r.vane_spacing_m);
  const double m = sphere_mass(r.vane_radius_m, r.vane_density_kg_m3);
  std::vector<int> members;
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    members.push_back(static_cast<int>(p.size()));
    p.add(static_cast<std::int64_t>(p.size()) + 1, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
          r.vane_radius_m, m);
  }
  auto vane = std::make_shared<AxisRotor>(members, offsets, Vec3(0.0, 0.0, r.vane_center_z_m), m,
                                          r.vane_radius_m, r.torque_n_m);
  vane->set_state(angle_rad, 0.0);
  vane->set_locked(true);
  vane->place_members(p, 0.0);
  return vane;
}

std::shared_ptr<Lid> add_lid(const config::RheometerSpec& r, const Vec3& g, ParticleState& p,
                             double z_m, double vz_m_s) {
  if (r.lid_model == config::LidModel::kPlate) {
    // No member spheres: z is the plate's underside, a wall the engine carries with it.
    auto plate = std::make_shared<PlateLid>(z_m, rheometer_lid_mass(r, g), g.z());
    plate->set_state(z_m, vz_m_s);
    return plate;
  }
  const LidLattice lattice =
      VerticalSlider::square_lattice(r.container_radius_m - r.lid_radius_m, r.lid_count);
  const double mass = rheometer_lid_mass(r, g);
  // Members carry M / n each, so the engine's per-particle kinetic energy adds up to the lid's.
  const double m = mass / static_cast<double>(lattice.offsets_m.size());
  std::vector<int> members;
  for (std::size_t k = 0; k < lattice.offsets_m.size(); ++k) {
    members.push_back(static_cast<int>(p.size()));
    p.add(static_cast<std::int64_t>(p.size()) + 1, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
          r.lid_radius_m, m);
  }
  auto lid = std::make_shared<VerticalSlider>(members, lattice.offsets_m, z_m, mass, g.z());
  lid->set_state(z_m, vz_m_s);
  lid->place_members(p, 0.0);
  return lid;
}

std::unique_ptr<Simulation> make_sim(const config::DemConfig& c, ParticleState p, const Bodies& b,
                                     int threads) {
  SimulationSetup s = common_setup(c);
  s.walls = rheometer_walls(c.rheo);
  s.particles = std::move(p);
  s.drive = Drive{};
  if (b.vane) s.bodies.push_back(b.vane);
  if (b.lid) s.bodies.push_back(b.lid);
  auto sim = std::make_unique<Simulation>(std::move(s));
  sim->set_threads(threads);
  return sim;
}

void run_for(Simulation& sim, std::int64_t steps, const std::string& phase,
             const PrepareProgress& progress) {
  sim.setup();
  const std::int64_t chunk = std::max<std::int64_t>(1, steps / 50);
  for (std::int64_t k = 0; k < steps; k += chunk) {
    sim.run(std::min(chunk, steps - k));
    if (progress) {
      progress(phase, static_cast<double>(std::min(k + chunk, steps)) / static_cast<double>(steps));
    }
  }
}

std::int64_t steps_for(double seconds, double dt) {
  return static_cast<std::int64_t>(std::llround(seconds / dt));
}

ParticleState free_grains(const Simulation& sim, std::int64_t count) {
  ParticleState g;
  const ParticleState& p = sim.particles();
  for (std::int64_t i = 0; i < count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    g.add(p.id[k], p.x[k], p.v[k], p.omega[k], p.radius[k], p.mass[k]);
  }
  return g;
}

double bed_top(const ParticleState& grains) {
  double top = -1e300;
  for (std::size_t i = 0; i < grains.size(); ++i) {
    top = std::max(top, grains.x[i].z() + grains.radius[i]);
  }
  return top;
}

// The vane must be buried: its top at least one grain diameter below the bed top (here the
// top of the highest grain, which is also where the lid lands).
void check_immersion(const config::RheometerSpec& r, const AxisRotor& vane, double top_m) {
  const double vane_top = vane.top_z();
  if (vane_top > top_m - 2.0 * r.radius_m) {
    std::ostringstream s;
    s << "config key 'scene.blade.center_z' is " << r.vane_center_z_m << " m: the vane's top at "
      << vane_top << " m is not at least a grain diameter (" << 2.0 * r.radius_m
      << " m) below the bed top at " << top_m << " m; lower the vane or raise scene.count (now "
      << r.count << ")";
    throw InputError(s.str());
  }
}

// Shakes the container with dz = A sin(2 pi f t) for a whole number of periods >= `seconds`
// from t = 0, so the walls end (up to the step's rounding) where they started and switching the
// drive off moves them by ~nothing; nothing happens when A or the duration is zero.
void shake_for(Simulation& sim, const config::DemConfig& c, double amplitude_m, double frequency_hz,
               double seconds, const std::string& phase, const PrepareProgress& progress) {
  if (!(seconds > 0.0 && amplitude_m > 0.0)) return;
  Drive shake;
  shake.amplitude_m = amplitude_m;
  shake.frequency_hz = frequency_hz;
  const double periods = std::ceil(seconds * frequency_hz);
  sim.reset_clock();
  sim.set_drive(shake);
  run_for(sim, steps_for(periods / frequency_hz, c.dt_s), phase, progress);
  sim.set_drive(Drive{});
  sim.reset_clock();
}

// The amplitude stepped down linearly from A to zero over a whole number n >= seconds f of
// periods: period k (1..n) shakes at A (n - k + 1) / (n + 1). Each period starts at a
// displacement of zero, so the walls stay continuous; a slowly decreasing agitation lets the
// grains settle into a denser state than an abrupt stop (annealing).
void taper_for(Simulation& sim, const config::DemConfig& c, double amplitude_m, double frequency_hz,
               double seconds, const std::string& phase, const PrepareProgress& progress) {
  if (!(seconds > 0.0 && amplitude_m > 0.0)) return;
  const auto n = static_cast<std::int64_t>(std::ceil(seconds * frequency_hz));
  const std::int64_t period_steps = steps_for(1.0 / frequency_hz, c.dt_s);
  for (std::int64_t k = 1; k <= n; ++k) {
    Drive shake;
    shake.amplitude_m = amplitude_m * static_cast<double>(n - k + 1) / static_cast<double>(n + 1);
    shake.frequency_hz = frequency_hz;
    sim.reset_clock();
    sim.set_drive(shake);
    sim.setup();
    sim.run(period_steps);
    if (progress) progress(phase, static_cast<double>(k) / static_cast<double>(n));
  }
  sim.set_drive(Drive{});
  sim.reset_clock();
}

RheometerPacking prepare_packing(const config::DemConfig& c, const PrepareProgress& progress,
                                 int threads) {
  const config::RheometerSpec& r = c.rheo;
  ParticleState vane_probe;
  std::vector<Vec3> obstacles;
  if (r.vane) {
    add_vane(r, vane_probe, 0.0);
    obstacles = vane_probe.x;
  }
  // A random pour fills the container up to its height: one from too high for dt is refused
  // before its grid is allocated (check_dt below sees the lattice's own top layer).
  if (!r.lattice_insertion) {
    check_pour_height(c, r.container_height_m - r.radius_m, r.radius_m,
                      sphere_mass(r.radius_m, r.density_kg_m3));
  }
  ParticleState grains = r.lattice_insertion
                             ? lattice_positions(r, obstacles, r.vane_radius_m)
                             : pour_positions(r, c.seed, obstacles, r.vane_radius_m);
  check_dt(c, grains);
  sort_spatially(grains, 2.0 * r.radius_m);

  // Phase 1: grains and the (locked) vane; pour, compact, rest.
  Bodies b1;
  ParticleState p1 = grains;
  if (r.vane) b1.vane = add_vane(r, p1, 0.0);
  auto sim = make_sim(c, std::move(p1), b1, threads);
  // The seed shakes "during the pouring": the container shakes from the moment the grains are
  // released, so they land on, and settle into, an agitated bed.
  shake_for(*sim, c, r.pour_shake_amplitude_m, r.pour_shake_frequency_hz, r.pour_shake_duration_s,
            "pouring (shaken)", progress);
  taper_for(*sim, c, r.pour_shake_amplitude_m, r.pour_shake_frequency_hz, r.pour_shake_taper_s,
            "pouring (shaking tapered off)", progress);
  run_for(*sim, steps_for(r.settle_time_s, c.dt_s), "pouring", progress);
  shake_for(*sim, c, r.compact_amplitude_m, r.compact_frequency_hz, r.compact_time_s, "compacting",
            progress);
  run_for(*sim, steps_for(r.rest_time_s, c.dt_s), "resting", progress);
  ParticleState settled = free_grains(*sim, r.count);
  const double top = bed_top(settled);
  if (r.vane) check_immersion(r, *b1.vane, top);

  // Phase 2: the lid placed just above the highest grain, then settled with the vane locked.
  Bodies b2;
  ParticleState p2 = settled;
  if (r.vane) b2.vane = add_vane(r, p2, 0.0);
  // The lid's underside `gap` above the highest grain: for spheres their centres are a member
  // radius higher, for the plate z is the underside itself.
  const double lid_z =
      top + r.lid_gap_m + (r.lid_model == config::LidModel::kPlate ? 0.0 : r.lid_radius_m);
  b2.lid = add_lid(r, c.gravity, p2, lid_z, 0.0);
  auto sim2 = make_sim(c, std::move(p2), b2, threads);
  run_for(*sim2, steps_for(r.lid_settle_time_s, c.dt_s), "lid settling", progress);

  RheometerPacking out;
  out.grains = free_grains(*sim2, r.count);
  out.lid_z_m = b2.lid->z();
  out.lid_vz_m_s = b2.lid->vz();
  out.vane_angle_rad = b2.vane ? b2.vane->angle() : 0.0;
  out.metrics =
      measure_packing(r, out.grains, out.lid_z_m, r.lid_model == config::LidModel::kPlate);
  out.metrics_recorded = true;
  // The grains leave in x order (the metrics above are those of the pour order, bit for bit):
  // the runs from this packing split it between threads by planes (sort_along_x).
  sort_along_x(out.grains);
  out.preparation = preparation_of(r);
  return out;
}

}  // namespace

std::vector<Wall> rheometer_walls(const config::RheometerSpec& r) {
  std::vector<Wall> walls{
      make_wall(Disk{Vec3(0.0, 0.0, 0.0), Vec3(0.0, 0.0, 1.0), r.disk_radius_m},
                "container floor (disk)"),
      make_wall(Cone{r.disk_radius_m, r.container_radius_m, 0.0, r.cone_height_m},
                "container funnel (cone)"),
      make_wall(Cylinder{r.container_radius_m, 0.0, 0.0, r.cone_height_m, r.container_height_m},
                "container side (cylinder)")};
  for (Wall& w : walls) w.tangential = r.wall_friction;
  return walls;
}

double rheometer_lid_mass(const config::RheometerSpec& r, const Vec3& gravity) {
  const double g = gravity.norm();
  if (!(g > 0.0))
    throw InputError(
        "config key 'gravity' is zero: the lid's mass M = p pi R^2 / g "
        "needs gravity");
  return r.pressure_pa * std::numbers::pi * r.container_radius_m * r.container_radius_m / g;
}

std::unique_ptr<Simulation> build_rheometer(const config::DemConfig& c,
                                            const PrepareProgress& progress, int threads) {
  const config::RheometerSpec& r = c.rheo;
  RheometerPacking packing;
  if (!r.packing_path.empty()) {
    packing = read_rheometer_packing(r.packing_path, r);
    check_dt(c, packing.grains);
  } else {
    packing = prepare_packing(c, progress, threads);
    if (!r.save_packing_path.empty()) write_rheometer_packing(r.save_packing_path, r, packing);
  }
  Bodies b;
  ParticleState p = packing.grains;
  if (r.vane) {
    b.vane = add_vane(r, p, packing.vane_angle_rad);
    b.vane->set_locked(false);
    b.vane->set_external_torque(r.torque_n_m);
  }
  if (r.lid_model != config::LidModel::kNone)
    b.lid = add_lid(r, c.gravity, p, packing.lid_z_m, packing.lid_vz_m_s);
  auto sim = make_sim(c, std::move(p), b, threads);
  sim->set_drive(c.drive);
  sim->setup();
  return sim;
}

std::map<std::string, double> rheometer_packing_summary(const config::DemConfig& c,
                                                        const Simulation& sim) {
  const config::RheometerSpec& r = c.rheo;
  RheometerPacking pk;
  if (!r.packing_path.empty()) {
    pk = read_rheometer_packing(r.packing_path, r);
  } else {
    // Prepared in this process: the simulation starts from the packing itself.
    pk.grains = free_grains(sim, r.count);
    const auto lid = find_lid(sim);
    pk.metrics = measure_packing(r, pk.grains, lid ? lid->z() : PackingMetrics::kUnknown,
                                 r.lid_model == config::LidModel::kPlate);
    pk.metrics_recorded = true;
    pk.preparation = preparation_of(r);
    pk.prepared_pressure_pa = r.pressure_pa;
  }
  const PackingMetrics& m = pk.metrics;
  const PreparationRecord& p = pk.preparation;
  return {{"packing_solid_fraction", m.solid_fraction},
          {"packing_bed_height_m", m.bed_height_m},
          {"packing_lid_z_m", m.lid_z_m},
          {"packing_bed_top_m", m.bed_top_m},
          {"packing_metrics_recorded", pk.metrics_recorded ? 1.0 : 0.0},
          {"packing_preparation_known", p.known ? 1.0 : 0.0},
          {"packing_pour_shake_amplitude_m", p.pour_shake_amplitude_m},
          {"packing_pour_shake_frequency_hz", p.pour_shake_frequency_hz},
          {"packing_pour_shake_duration_s", p.pour_shake_duration_s},
          {"packing_pour_shake_taper_s", p.pour_shake_taper_s},
          {"packing_prepared_pressure_pa", pk.prepared_pressure_pa}};
}

std::shared_ptr<AxisRotor> find_vane(const Simulation& sim) {
  for (const auto& b : sim.bodies()) {
    if (auto v = std::dynamic_pointer_cast<AxisRotor>(b)) return v;
  }
  return nullptr;
}

std::shared_ptr<Lid> find_lid(const Simulation& sim) {
  for (const auto& b : sim.bodies()) {
    if (auto l = std::dynamic_pointer_cast<Lid>(b)) return l;
  }
  return nullptr;
}

}  // namespace vibro::scenes
