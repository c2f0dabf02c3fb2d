#include "scenes/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "core/errors.hpp"
#include "engine/timestep_check.hpp"
#include "neighbor/verlet_list.hpp"
#include "scenes/rheometer.hpp"
#include "scenes/shaken_box.hpp"

namespace vibro::scenes {

namespace {

// True when x is on the wrong side of the wall (outside the container it bounds).
bool outside(const Wall& w, const Vec3& x, double z_shift) {
  const double z = x.z() - (w.moving ? z_shift : 0.0);
  switch (w.shape.index()) {
    case 0: {
      const Plane& p = std::get<Plane>(w.shape);
      Vec3 q = x;
      q.z() = z;
      return p.signed_distance(q) < 0.0;
    }
    case 1: {
      const Cylinder& c = std::get<Cylinder>(w.shape);
      return z >= c.zmin && z <= c.zmax && c.axial_distance(x) > c.radius;
    }
    case 2: {
      const Cone& c = std::get<Cone>(w.shape);
      return z >= c.z_bottom && z <= c.z_top &&
             std::hypot(x.x() - c.cx, x.y() - c.cy) > c.radius_at(z);
    }
    default: {
      const Disk& d = std::get<Disk>(w.shape);
      const Vec3 rel = Vec3(x.x(), x.y(), z) - d.center;
      const double h = rel.dot(d.normal);
      return h < 0.0 && (rel - h * d.normal).norm() <= d.radius;
    }
  }
}

}  // namespace

double sphere_mass(double radius, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

SimulationSetup common_setup(const config::DemConfig& c) {
  SimulationSetup s;
  s.walls = c.walls;
  s.material = c.material;
  s.drive = c.drive;
  s.gravity = c.gravity;
  s.dt_s = c.dt_s;
  s.skin_m = c.skin_m;
  s.prune_margin_m = c.prune_margin_m;
  s.track_energy = c.track_energy;
  s.max_overlap_ratio = c.max_overlap_ratio;
  return s;
}

namespace {

// Free fall adds speed too (issue 24.4: grains released 20 m above the floor hit it at 20 m/s,
// exit 0): sqrt(2 |g| h), h the highest grain's height (its underside) above the lowest floor (a
// plane or disk facing up against gravity). Grains placed one by one (scene kind particles) may
// not fall faster than time.max_impact_velocity. A pour (the shaken box's random insertion, the
// rheometer's pour above the funnel) lands at its fall speed by design (examples/shaken_bed.yaml
// inserts up to 12 cm high and lands at 1.54 m/s, the rheometer's default pour 1.37 m/s): dt is
// checked for impacts at that speed (plus the walls' speed while the rheometer pours shaken), and
// a pour too high for dt is refused naming the key that sets its height. A rheometer's packing
// is a settled bed: it does not fall.
struct FreeFall {
  double speed_m_s = 0.0, height_m = 0.0, floor_m = 0.0;
  std::int64_t id = 0;
};

FreeFall free_fall(const config::DemConfig& c, const std::vector<Wall>& walls,
                   const ParticleState& grains) {
  FreeFall f;
  const double g = c.gravity.norm();
  if (!(g > 0.0) || grains.size() == 0) return f;
  const Vec3 up = -c.gravity / g;
  double floor = std::numeric_limits<double>::infinity();
  for (const Wall& w : walls) {
    if (const auto* p = std::get_if<Plane>(&w.shape); p && p->normal.dot(up) > 0.99) {
      floor = std::min(floor, p->point.dot(up));
    } else if (const auto* d = std::get_if<Disk>(&w.shape); d && d->normal.dot(up) > 0.99) {
      floor = std::min(floor, d->center.dot(up));
    }
  }
  if (!std::isfinite(floor)) return f;
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const double h = grains.x[i].dot(up) - grains.radius[i];
    if (h > top) top = h, f.id = grains.id[i];
  }
  f.floor_m = floor;
  f.height_m = std::max(0.0, top - floor);
  f.speed_m_s = std::sqrt(2.0 * g * f.height_m);
  return f;
}

// The pour of a scene (none for kind particles and for a rheometer read from its packing): the
// key that sets its height, the walls it falls into and their speed while it falls.
struct Pour {
  std::string key;
  double value = 0.0;
  std::string remedy;
  std::vector<Wall> walls;
  double wall_speed_m_s = 0.0;
};

std::optional<Pour> pour_of(const config::DemConfig& c) {
  if (c.kind == config::SceneKind::kShakenBox) {
    // The walls rest while the inserted grains settle (build_shaken_box).
    return Pour{"scene.insert.zmax", c.box.insert_zmax_m,
                "lower scene.insert.zmax (the insertion region's top) or time.dt", c.walls, 0.0};
  }
  if (c.kind != config::SceneKind::kRheometer || !c.rheo.packing_path.empty()) return {};
  const config::RheometerSpec& r = c.rheo;
  Pour p;
  p.walls = rheometer_walls(r);
  // The container shakes from the pour's start (scene.prepare.pour_shake).
  if (r.pour_shake_duration_s > 0.0 || r.pour_shake_taper_s > 0.0) {
    p.wall_speed_m_s =
        2.0 * std::numbers::pi * r.pour_shake_frequency_hz * r.pour_shake_amplitude_m;
  }
  if (r.lattice_insertion) {
    p.key = "scene.prepare.insertion.spacing";
    p.value = r.lattice_spacing_m;
    p.remedy =
        "a smaller spacing (or fewer grains, scene.count) lowers the lattice's top layer; or "
        "lower time.dt";
  } else {
    p.key = "scene.container.height";
    p.value = r.container_height_m;
    p.remedy = "lower scene.container.height (the pour fills the container up to it) or time.dt";
  }
  return p;
}

// InputError for a pour whose impacts dt does not resolve (`verdict` at the pour's speed).
[[noreturn]] void refuse_pour(const config::DemConfig& c, const Pour& pour, const FreeFall& fall,
                              const std::string& verdict) {
  std::ostringstream s;
  s << "config key '" << pour.key << "' is " << pour.value << " m: the pour releases grains up to "
    << fall.height_m << " m above the lowest floor (z = " << fall.floor_m
    << " m), which they hit at sqrt(2 |g| h) = " << fall.speed_m_s << " m/s";
  if (pour.wall_speed_m_s > 0.0) {
    s << " plus the walls' " << pour.wall_speed_m_s
      << " m/s while the pour is shaken (scene.prepare.pour_shake)";
  }
  s << ", above time.max_impact_velocity = " << c.max_impact_velocity_m_s << " m/s: " << verdict
    << "; " << pour.remedy << " (nothing was inserted)";
  throw InputError(s.str());
}

// Checks dt against the shortest contact time among the grains: two equal grains of each
// (radius, mass) meeting at max_impact_velocity (or at a pour's impact speed); `warn`: print the
// verdict's warnings (a dt resolving contacts with fewer than 20 steps).
void check_dt_for(const config::DemConfig& c, const ParticleState& grains, bool warn) {
  // The check below assumes no impact faster than max_impact_velocity: a grain that starts
  // faster (a packing file's row, an explicit list) is refused, not left to tunnel.
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const double speed = grains.v[i].norm() + grains.omega[i].norm() * grains.radius[i];
    if (!(speed <= c.max_impact_velocity_m_s)) {
      std::ostringstream s;
      const std::string& pack = c.rheo.packing_path;
      s << "grain " << grains.id[i]
        << (c.kind == config::SceneKind::kRheometer && !pack.empty() ? " of packing '" + pack + "'"
                                                                     : std::string())
        << " starts at speed |v| + |omega| r = " << speed
        << " m/s, expected at most time.max_impact_velocity = " << c.max_impact_velocity_m_s
        << " m/s (the speed dt is checked for)";
      throw InputError(s.str());
    }
  }
  const std::optional<Pour> pour = pour_of(c);
  FreeFall fall;
  if (c.kind == config::SceneKind::kParticles) fall = free_fall(c, c.walls, grains);
  if (pour) fall = free_fall(c, pour->walls, grains);
  if (c.kind == config::SceneKind::kParticles && fall.speed_m_s > c.max_impact_velocity_m_s) {
    std::ostringstream s;
    s << "grain " << fall.id << " starts " << fall.height_m
      << " m above the lowest floor (z = " << fall.floor_m
      << " m) and falls onto it at sqrt(2 |g| h) = " << fall.speed_m_s
      << " m/s, expected at most time.max_impact_velocity = " << c.max_impact_velocity_m_s
      << " m/s (the speed dt is checked for): place the grains lower, or raise "
         "time.max_impact_velocity (dt is then checked for that speed)";
    throw InputError(s.str());
  }
  const double impact =
      std::max(c.max_impact_velocity_m_s, fall.speed_m_s + (pour ? pour->wall_speed_m_s : 0.0));
  double radius = grains.radius[0], mass = grains.mass[0];
  double shortest = 1e300;
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const double tc =
        hertz_contact_time(c.material.kn, grains.radius[i] / 2.0, grains.mass[i] / 2.0, impact);
    if (tc < shortest) {
      shortest = tc;
      radius = grains.radius[i];
      mass = grains.mass[i];
    }
  }
  const TimestepVerdict v =
      check_timestep(c.dt_s, c.material.kn, radius / 2.0, mass / 2.0, impact, c.drive.frequency_hz);
  if (!v.error.empty() && pour && impact > c.max_impact_velocity_m_s) {
    refuse_pour(c, *pour, fall, v.error);
  }
  if (!v.error.empty()) throw InputError(v.error);
  if (warn) {
    for (const auto& w : v.warnings) std::cerr << "vibro: warning: " << w << "\n";
  }
}

}  // namespace

void check_dt(const config::DemConfig& c, const ParticleState& grains) {
  check_dt_for(c, grains, true);
}

void check_pour_height(const config::DemConfig& c, double top_z_m, double radius_m,
                       double mass_kg) {
  // One grain at rest where the pour's highest grain can be: what check_dt sees of it.
  ParticleState probe;
  probe.add(1, Vec3(0.0, 0.0, top_z_m), Vec3::Zero(), Vec3::Zero(), radius_m, mass_kg);
  check_dt_for(c, probe, false);  // its warnings are the inserted grains' (check_dt)
}

namespace {

// The grains in `order` (old indices), with ids renumbered 1.. in that order.
void reorder_and_renumber(ParticleState& p, const std::vector<std::size_t>& order) {
  ParticleState sorted;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    sorted.add(static_cast<std::int64_t>(k) + 1, p.x[i], p.v[i], p.omega[i], p.radius[i],
               p.mass[i]);
  }
  p = std::move(sorted);
}

}  // namespace

// Orders grains by cell (z, then y, then x, one diameter per cell) so that neighbours sit close
// in memory; ids are renumbered in the new order, so ids still follow the stored order.
void sort_spatially(ParticleState& p, double cell) {
  const std::size_t n = p.size();
  if (n == 0) return;
  Vec3 lo = p.x[0];
  for (const auto& x : p.x) lo = lo.cwiseMin(x);
  std::vector<std::pair<std::int64_t, std::size_t>> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 c = (p.x[i] - lo) / cell;
    const auto ix = static_cast<std::int64_t>(c.x()), iy = static_cast<std::int64_t>(c.y()),
               iz = static_cast<std::int64_t>(c.z());
    key[i] = {(iz * 4096 + iy) * 4096 + ix, i};
  }
  std::sort(key.begin(), key.end());
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = key[k].second;
  reorder_and_renumber(p, order);
}

void sort_along_x(ParticleState& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p.x[a].x() < p.x[b].x(); });
  reorder_and_renumber(p, order);
}

void check_initial_state(const ParticleState& p, const std::vector<Wall>& walls,
                         double overlap_tolerance) {
  VerletList list;
  list.build(p.x, p.radius, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int k = list.begin(i); k < list.end(i); ++k) {
      const int j = list.partner(k);
      const double d = p.radius[i] + p.radius[j] - (p.x[i] - p.x[j]).norm();
      const double ratio = d / std::min(p.radius[i], p.radius[j]);
      if (ratio > overlap_tolerance) {
        std::ostringstream s;
        s << "grains " << p.id[i] << " and " << p.id[j] << " overlap by " << ratio
          << " of the smaller radius, expected at most scene.overlap_tolerance = "
          << overlap_tolerance;
        throw InputError(s.str());
      }
    }
    for (const Wall& w : walls) {
      WallContact wc;
      if (w.contact(p.x[i], 0.0, wc) && wc.rsq < p.radius[i] * p.radius[i]) {
        const double ratio = (p.radius[i] - std::sqrt(wc.rsq)) / p.radius[i];
        if (ratio > overlap_tolerance) {
          std::ostringstream s;
          s << "grain " << p.id[i] << " overlaps " << w.name << " by " << ratio
            << " of its radius, expected at most scene.overlap_tolerance = " << overlap_tolerance;
          throw InputError(s.str());
        }
      }
      if (outside(w, p.x[i], 0.0)) {
        std::ostringstream s;
        s << "grain " << p.id[i] << " at (" << p.x[i].transpose() << ") m lies outside " << w.name
          << ": every grain must start inside the container";
        throw InputError(s.str());
      }
    }
  }
}

namespace {

std::unique_ptr<Simulation> build_simulation(const config::DemConfig& c,
                                             const PrepareProgress& progress, int threads) {
  if (c.kind == config::SceneKind::kRheometer) return build_rheometer(c, progress, threads);
  SimulationSetup s = common_setup(c);
  if (c.kind == config::SceneKind::kParticles) {
    for (const auto& ps : c.particles) {
      s.particles.add(ps.id, ps.x, ps.v, ps.omega, ps.radius_m,
                      sphere_mass(ps.radius_m, ps.density_kg_m3));
    }
    check_dt(c, s.particles);
    check_initial_state(s.particles, s.walls, c.overlap_tolerance);
    auto sim = std::make_unique<Simulation>(std::move(s));
    sim->set_threads(threads);
    sim->setup();
    return sim;
  }
  return build_shaken_box(c, std::move(s), progress, threads);
}

}  // namespace

Scene build_scene(const config::DemConfig& c, const PrepareProgress& progress, int threads) {
  Scene scene;
  scene.sim = build_simulation(c, progress, threads);
  scene.vane = find_vane(*scene.sim);
  scene.lid = find_lid(*scene.sim);
  // Read from the freshly prepared state (a resume overwrites it afterwards).
  if (c.kind == config::SceneKind::kRheometer) {
    scene.packing_record = rheometer_packing_summary(c, *scene.sim);
  }
  return scene;
}

}  // namespace vibro::scenes
