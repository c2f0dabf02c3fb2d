#include "config/dem_config.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"
#include "config/yaml_document.hpp"
#include "io/particles_csv.hpp"
#include "config/yaml_access.hpp"

namespace vibro::config {

namespace {

// The number of steps `seconds` lasts at `dt_s`, refused (naming `key`) above kMaxRunSteps: a
// huge duration would otherwise overflow the int64 step counter (llround of 1e20 is undefined
// and gave -9.2e18 steps) or start a run that could never end.
std::int64_t bounded_steps(const std::string& key_path, double seconds, double dt_s) {
  const double steps = seconds / dt_s;
  if (!(steps <= static_cast<double>(kMaxRunSteps))) {
    std::ostringstream s;
    s << "config key '" << key_path << "' is " << seconds << " s, which at time.dt = " << dt_s
      << " s is " << steps << " steps; expected at most " << static_cast<double>(kMaxRunSteps)
      << " steps";
    throw InputError(s.str());
  }
  return static_cast<std::int64_t>(std::llround(steps));
}

// Refuses a grain count above kMaxGrains (the insertion and neighbour grids are O(count)).
std::int64_t bounded_count(YamlMap& m, const std::string& key, std::int64_t count) {
  if (count <= 0 || count > kMaxGrains) {
    m.fail(key, "is " + std::to_string(count) + ", expected an integer in [1, " +
                    std::to_string(kMaxGrains) + "]");
  }
  return count;
}

// output.snapshots: a list of times of the measuring run, each at the nearest step.
void parse_snapshots(YamlMap& out, DemConfig& c) {
  const YAML::Node list = out.raw("snapshots");
  if (!list.IsSequence() || list.size() == 0) {
    out.fail("snapshots", "is " + describe(list) + ", expected a non-empty list of times [s]");
  }
  const double t_end = static_cast<double>(c.steps) * c.dt_s;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string element = "element " + std::to_string(k);
    double t = 0.0;
    try {
      t = list[k].as<double>();
    } catch (const YAML::Exception&) {
      out.fail("snapshots", element + " is " + describe(list[k]) + ", expected a time [s]");
    }
    std::ostringstream what;
    what << std::setprecision(17);
    if (!std::isfinite(t) || t <= 0.0) {
      what << element << " is " << t << ", expected a positive time [s]";
      out.fail("snapshots", what.str());
    }
    if (t > t_end * (1.0 + 1e-12)) {
      what << element << " is " << t << " s, expected a time within the run (it lasts " << t_end
           << " s)";
      out.fail("snapshots", what.str());
    }
    const auto step = std::min<std::int64_t>(std::llround(t / c.dt_s), c.steps);
    if (!c.snapshot_times_s.empty() && t <= c.snapshot_times_s.back()) {
      what << element << " is " << t << ", expected times in increasing order (after "
           << c.snapshot_times_s.back() << ")";
      out.fail("snapshots", what.str());
    }
    if (!c.snapshot_steps.empty() && step == c.snapshot_steps.back()) {
      what << element << " is " << t << " s, which falls on the same step (" << step
           << ") as the previous time " << c.snapshot_times_s.back() << " s; expected times at "
           << "least one time step (" << c.dt_s << " s) apart";
      out.fail("snapshots", what.str());
    }
    c.snapshot_times_s.push_back(t);
    c.snapshot_steps.push_back(step);
  }
}


Vec3 unit(YamlMap& m, const std::string& key, const Vec3& fallback) {
  const Vec3 n = m.vec3(key, fallback);
  const double len = n.norm();
  if (!(len > 0.0)) m.fail(key, "is the zero vector, expected a direction");
  return n / len;
}

Wall parse_wall(YamlMap m) {
  const std::string type = m.choice("type", {"plane", "cylinder", "cone", "disk"});
  Wall w;
  w.moving = m.boolean("moving", false);
  w.tangential = m.boolean("friction", true);
  w.name = m.path() + " (" + type + ")";
  if (type == "plane") {
    w.shape = Plane{m.vec3("point"), unit(m, "normal", Vec3(0, 0, 1))};
  } else if (type == "cylinder") {
    m.choice("axis", {"z"}, "z");
    Cylinder c;
    c.radius = m.positive("radius");
    const auto center = m.has("center") ? m.numbers("center", 2) : std::vector<double>{0, 0};
    c.cx = center[0];
    c.cy = center[1];
    c.zmin = m.number("zmin", -1e30);
    c.zmax = m.number("zmax", 1e30);
    if (!(c.zmax > c.zmin)) m.fail("zmax", "must be above zmin");
    w.shape = c;
  } else if (type == "cone") {
    m.choice("axis", {"z"}, "z");
    Cone c;
    c.r_bottom = m.non_negative("r_bottom");
    c.r_top = m.non_negative("r_top");
    c.z_bottom = m.number("z_bottom");
    c.z_top = m.number("z_top");
    if (!(c.z_top > c.z_bottom)) m.fail("z_top", "must be above z_bottom");
    if (c.r_bottom == c.r_top) m.fail("r_top", "equals r_bottom: use a cylinder");
    const auto center = m.has("center") ? m.numbers("center", 2) : std::vector<double>{0, 0};
    c.cx = center[0];
    c.cy = center[1];
    w.shape = c;
  } else {
    w.shape = Disk{m.vec3("center"), unit(m, "normal", Vec3(0, 0, 1)), m.positive("radius")};
  }
  m.finish();
  return w;
}

std::string resolve(const std::string& path, const std::string& base_dir) {
  std::filesystem::path p(path);
  if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
  return p.string();
}

void parse_rheometer(YamlMap& scene, const std::string& base_dir, RheometerSpec& r) {
  if (scene.has("walls")) {
    scene.fail("walls", "is given, but the rheometer builds its own container (scene.container)");
  }
  r.amplitude_m = scene.non_negative("amplitude", r.amplitude_m);
  r.frequency_hz = scene.positive("frequency", r.frequency_hz);
  r.pressure_pa = scene.positive("pressure", r.pressure_pa);
  r.vane = scene.boolean("vane", true);
  r.torque_n_m = scene.number("torque", r.torque_n_m);
  if (scene.has("packing")) r.packing_path = resolve(scene.text("packing"), base_dir);
  if (scene.has("save_packing")) r.save_packing_path = resolve(scene.text("save_packing"), base_dir);
  r.count = bounded_count(scene, "count", scene.integer("count", r.count));
  r.radius_m = scene.positive("radius", r.radius_m);
  r.density_kg_m3 = scene.positive("density", r.density_kg_m3);

  YamlMap box = scene.map("container");
  r.disk_radius_m = box.positive("disk_radius", r.disk_radius_m);
  r.cone_height_m = box.positive("cone_height", r.cone_height_m);
  r.container_radius_m = box.positive("radius", r.container_radius_m);
  r.container_height_m = box.positive("height", r.container_height_m);
  r.wall_friction = box.boolean("friction", true);
  if (!(r.container_radius_m > r.disk_radius_m)) box.fail("radius", "must exceed disk_radius");
  if (!(r.container_height_m > r.cone_height_m)) box.fail("height", "must exceed cone_height");
  box.finish();

  YamlMap blade = scene.map("blade");
  const std::int64_t n_long = blade.integer("long", r.vane_long);
  const std::int64_t n_high = blade.integer("high", r.vane_high);
  if (n_long < 1 || n_long > 1000) blade.fail("long", "expected an integer in [1, 1000]");
  if (n_high < 1 || n_high > 1000) blade.fail("high", "expected an integer in [1, 1000]");
  r.vane_long = static_cast<int>(n_long);
  r.vane_high = static_cast<int>(n_high);
  r.vane_radius_m = blade.positive("radius", r.radius_m);
  r.vane_spacing_m = blade.positive("spacing", 1.5 * r.vane_radius_m);
  r.vane_center_z_m = blade.number("center_z", r.vane_center_z_m);
  r.vane_density_kg_m3 = blade.positive("density", r.density_kg_m3);
  blade.finish();

  YamlMap lid = scene.map("lid");
  r.lid_model = lid.choice("model", {"spheres", "plate", "none"}, "spheres");
  if (r.lid_model == "plate") {
    // The plate is one analytic surface: a member count or radius would be silently ignored.
    for (const char* key : {"count", "radius"}) {
      if (lid.has(key)) {
        lid.fail(key, "applies to the glued-sphere lid only; scene.lid.model is 'plate' (a "
                      "flat disk of the container's radius), remove the key");
      }
    }
  }
  const std::int64_t lid_count = lid.integer("count", r.lid_count);
  if (lid_count < 1 || lid_count > 10000000) lid.fail("count", "expected a positive integer");
  r.lid_count = static_cast<int>(lid_count);
  r.lid_radius_m = lid.positive("radius", r.radius_m);
  r.lid_gap_m = lid.non_negative("gap", r.lid_gap_m);
  if (!(r.container_radius_m > r.lid_radius_m)) {
    lid.fail("radius", "must be below scene.container.radius");
  }
  lid.finish();

  YamlMap prep = scene.map("prepare");
  r.settle_time_s = prep.non_negative("settle_time", r.settle_time_s);
  YamlMap pour = prep.map("pour_shake");
  r.pour_shake_amplitude_m = pour.non_negative("amplitude", r.pour_shake_amplitude_m);
  r.pour_shake_frequency_hz = pour.positive("frequency", r.pour_shake_frequency_hz);
  r.pour_shake_duration_s = pour.non_negative("duration", r.pour_shake_duration_s);
  r.pour_shake_taper_s = pour.non_negative("taper", r.pour_shake_taper_s);
  pour.finish();
  YamlMap compact = prep.map("compact");
  r.compact_amplitude_m = compact.non_negative("amplitude", r.compact_amplitude_m);
  r.compact_frequency_hz = compact.positive("frequency", r.compact_frequency_hz);
  r.compact_time_s = compact.non_negative("time", r.compact_time_s);
  compact.finish();
  r.rest_time_s = prep.non_negative("rest_time", r.rest_time_s);
  r.lid_settle_time_s = prep.non_negative("lid_settle_time", r.lid_settle_time_s);
  prep.finish();
}

void parse_scene(YamlMap scene, const std::string& base_dir, DemConfig& c) {
  c.kind = scene.choice("kind", {"particles", "shaken_box", "rheometer"});
  if (c.kind == "rheometer") {
    parse_rheometer(scene, base_dir, c.rheo);
    scene.finish();
    return;
  }
  if (scene.has("walls")) {
    const YAML::Node walls = scene.raw("walls");
    if (!walls.IsSequence()) scene.fail("walls", "is " + describe(walls) + ", expected a list");
    for (std::size_t i = 0; i < walls.size(); ++i) {
      c.walls.push_back(parse_wall(YamlMap(walls[i], scene.key_path("walls") + "[" +
                                                          std::to_string(i) + "]")));
    }
  }
  if (c.kind == "particles") {
    c.overlap_tolerance = scene.non_negative("overlap_tolerance", 0.02);
    const bool inline_list = scene.has("particles");
    const bool file = scene.has("particles_file");
    if (inline_list == file) {
      scene.fail("particles", "give exactly one of 'particles' (a list) or 'particles_file'");
    }
    if (file) {
      std::filesystem::path p(scene.text("particles_file"));
      if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
      c.particles = io::read_particles_csv(p.string());
    } else {
      const YAML::Node list = scene.raw("particles");
      if (!list.IsSequence()) {
        scene.fail("particles", "is " + describe(list) + ", expected a list");
      }
      for (std::size_t i = 0; i < list.size(); ++i) {
        YamlMap pm(list[i], scene.key_path("particles") + "[" + std::to_string(i) + "]");
        ParticleSpec p;
        p.id = pm.integer("id", static_cast<std::int64_t>(i + 1));
        p.x = pm.vec3("x");
        p.v = pm.vec3("v", Vec3::Zero());
        p.omega = pm.vec3("omega", Vec3::Zero());
        p.radius_m = pm.positive("radius", 0.002);
        p.density_kg_m3 = pm.positive("density", 8057.0);
        pm.finish();
        c.particles.push_back(p);
      }
    }
    if (c.particles.empty()) scene.fail("particles", "is empty, expected at least one grain");
    for (std::size_t i = 0; i < c.particles.size(); ++i) {
      const auto& p = c.particles[i];
      const std::string name = "scene.particles[" + std::to_string(i) + "]";
      if (!(p.radius_m > 0.0)) {
        throw InputError("config key '" + name + ".radius' is " + std::to_string(p.radius_m) +
                         ", expected a positive number");
      }
      if (!(p.density_kg_m3 > 0.0)) {
        throw InputError("config key '" + name + ".density' is " +
                         std::to_string(p.density_kg_m3) + ", expected a positive number");
      }
      // A particles file is read by io/particles_csv (finite values); inline lists by YamlMap.
      if (!(p.x.cwiseAbs().maxCoeff() <= kMaxCoordinate_m)) {
        std::ostringstream s;
        s << "config key '" << name << ".x' is [" << p.x.transpose()
          << "] m, expected coordinates within +-" << kMaxCoordinate_m << " m";
        throw InputError(s.str());
      }
    }
  } else {
    ShakenBoxSpec& b = c.box;
    b.count = bounded_count(scene, "count", scene.integer("count"));
    b.radius_m = scene.positive("radius", 0.002);
    b.density_kg_m3 = scene.positive("density", 8057.0);
    YamlMap ins = scene.map("insert");
    const auto center = ins.has("center") ? ins.numbers("center", 2) : std::vector<double>{0, 0};
    b.insert_cx = center[0];
    b.insert_cy = center[1];
    b.insert_radius_m = ins.positive("radius");
    b.insert_zmin_m = ins.number("zmin");
    b.insert_zmax_m = ins.number("zmax");
    if (!(b.insert_zmax_m > b.insert_zmin_m)) ins.fail("zmax", "must be above zmin");
    ins.finish();
    b.settle_time_s = scene.non_negative("settle_time", 0.2);
    if (c.walls.empty()) scene.fail("walls", "is empty: a shaken box needs a container");
  }
  scene.finish();
}

}  // namespace

DemConfig parse_dem_config(const std::string& yaml_text, const std::string& base_dir) {
  const YAML::Node root = load_one_yaml_document(yaml_text, "config");
  DemConfig c;
  c.yaml_text = yaml_text;
  YamlMap top(root, "");
  parse_scene(top.map("scene"), base_dir, c);

  YamlMap mat = top.map("material");
  c.material.kn = mat.positive("kn", c.material.kn);
  c.material.kt = mat.positive("kt", c.material.kt);
  c.material.gamma_n = mat.non_negative("gamma_n", c.material.gamma_n);
  c.material.gamma_t = mat.non_negative("gamma_t", c.material.gamma_t);
  c.material.mu = mat.non_negative("mu", c.material.mu);
  c.material.tangential_damping = mat.boolean("tangential_damping", true);
  mat.finish();

  YamlMap time = top.map("time");
  c.dt_s = time.positive("dt", 1e-5);
  if (c.kind == "rheometer") {
    // The run is the transient t0 followed by the measurement window T.
    if (time.has("steps") || time.has("duration")) {
      time.fail(time.has("steps") ? "steps" : "duration",
                "is given, but a rheometer run lasts time.transient + time.measure");
    }
    c.rheo.transient_s = time.positive("transient", c.rheo.transient_s);
    c.rheo.measure_s = time.positive("measure", c.rheo.measure_s);
    bounded_steps("time.transient", c.rheo.transient_s, c.dt_s);
    bounded_steps("time.measure", c.rheo.measure_s, c.dt_s);
    c.steps = bounded_steps("time.transient + time.measure",
                            c.rheo.transient_s + c.rheo.measure_s, c.dt_s);
    // The preparation phases run at the same dt (scenes/rheometer.cpp); the compaction lasts a
    // whole number of drive periods, at most one period more than its time.
    const RheometerSpec& r = c.rheo;
    bounded_steps("scene.prepare.settle_time", r.settle_time_s, c.dt_s);
    bounded_steps("scene.prepare.compact.time", r.compact_time_s + 1.0 / r.compact_frequency_hz,
                  c.dt_s);
    bounded_steps("scene.prepare.rest_time", r.rest_time_s, c.dt_s);
    bounded_steps("scene.prepare.lid_settle_time", r.lid_settle_time_s, c.dt_s);
  }
  if (c.kind == "shaken_box") bounded_steps("scene.settle_time", c.box.settle_time_s, c.dt_s);
  if (c.kind != "rheometer") {
    const bool has_steps = time.has("steps"), has_duration = time.has("duration");
    if (has_steps == has_duration) {
      time.fail("steps", "give exactly one of 'steps' or 'duration'");
    } else if (has_steps) {
      c.steps = time.integer("steps");
      if (c.steps < 0 || c.steps > kMaxRunSteps) {
        time.fail("steps", "is " + std::to_string(c.steps) +
                               (c.steps < 0 ? " (negative)" : " (too many)") +
                               ", expected an integer in [0, " + std::to_string(kMaxRunSteps) +
                               "]");
      }
    } else {
      c.steps = bounded_steps("time.duration", time.positive("duration"), c.dt_s);
    }
  }
  c.max_impact_velocity_m_s = time.positive("max_impact_velocity", 1.0);
  time.finish();
  // dt is checked against impacts at max_impact_velocity (scenes/scene_builder.cpp), so a grain
  // that starts faster would meet contacts the check never resolved (and tunnel through them).
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    const ParticleSpec& p = c.particles[i];
    const double speed = p.v.norm() + p.omega.norm() * p.radius_m;
    if (!(speed <= c.max_impact_velocity_m_s)) {
      std::ostringstream s;
      s << "config key 'scene.particles[" << i << "].v' (grain id " << p.id << "): speed |v| + |omega| r = "
        << speed << " m/s, expected at most time.max_impact_velocity = "
        << c.max_impact_velocity_m_s << " m/s (raise it to allow faster grains; dt is checked "
        << "against it)";
      throw InputError(s.str());
    }
  }

  c.gravity = top.vec3("gravity", Vec3(0.0, 0.0, -9.81));
  // Gravity adds |g| dt to a grain's speed in every step: more than time.max_impact_velocity in
  // one step and a grain resting on a wall strikes it faster than dt was checked for. (Found by
  // the fuzzer: |g| = 1e300 overflowed |g|^2, giving a NaN runaway bound in `dem` and "inf" in
  // the LAMMPS export with exit 0; |g| = 1e10 m/s^2 pushed grains through the walls.)
  const double gravity_step_m_s =
      std::hypot(c.gravity.x(), c.gravity.y(), c.gravity.z()) * c.dt_s;
  if (!(gravity_step_m_s <= c.max_impact_velocity_m_s)) {
    std::ostringstream s;
    s << "config key 'gravity': |g| dt = " << gravity_step_m_s
      << " m/s (the speed gravity adds in one step), expected at most time.max_impact_velocity = "
      << c.max_impact_velocity_m_s << " m/s (the speed dt is checked for)";
    throw InputError(s.str());
  }

  YamlMap drive = top.map("drive");
  c.drive.amplitude_m = drive.non_negative("amplitude", 0.0);
  c.drive.frequency_hz = drive.non_negative("frequency", 0.0);
  if (c.drive.amplitude_m > 0.0 && !(c.drive.frequency_hz > 0.0)) {
    drive.fail("frequency", "must be positive when the amplitude is");
  }
  c.drive.phase_rad = drive.number("phase", 0.0);
  c.drive.offset_m = drive.number("offset", 0.0);
  c.drive.velocity =
      drive.choice("velocity", {"analytic", "backward_difference"}, "analytic") == "analytic"
          ? WallVelocity::kAnalytic
          : WallVelocity::kBackwardDifference;
  drive.finish();
  if (c.kind == "rheometer") {
    // The measuring run's drive comes from scene.amplitude / scene.frequency.
    if (c.drive.amplitude_m != 0.0 || c.drive.frequency_hz != 0.0) {
      throw InputError("config key 'drive' is given for a rheometer scene, expected the drive in "
                       "scene.amplitude and scene.frequency");
    }
    c.drive.amplitude_m = c.rheo.amplitude_m;
    c.drive.frequency_hz = c.rheo.frequency_hz;
  }
  // The walls hit grains at up to their peak speed 2 pi f A; dt is checked for impacts up to
  // time.max_impact_velocity only, so a faster drive is not resolved (an amplitude of 1e6 m
  // gave K = 1e9 J with exit 0).
  auto check_wall_speed = [&](const std::string& keys, double amplitude_m, double frequency_hz) {
    const double speed = 2.0 * std::numbers::pi * frequency_hz * amplitude_m;
    if (!(speed <= c.max_impact_velocity_m_s)) {
      std::ostringstream s;
      s << "config keys '" << keys << "' (A = " << amplitude_m << " m, f = " << frequency_hz
        << " Hz) move the walls at up to 2 pi f A = " << speed
        << " m/s, expected at most time.max_impact_velocity = " << c.max_impact_velocity_m_s
        << " m/s (the speed dt is checked for; raise it to allow a faster drive)";
      throw InputError(s.str());
    }
  };
  if (c.kind == "rheometer") {
    check_wall_speed("scene.amplitude, scene.frequency", c.drive.amplitude_m,
                     c.drive.frequency_hz);
    check_wall_speed("scene.prepare.compact.amplitude, scene.prepare.compact.frequency",
                     c.rheo.compact_amplitude_m, c.rheo.compact_frequency_hz);
  } else {
    check_wall_speed("drive.amplitude, drive.frequency", c.drive.amplitude_m,
                     c.drive.frequency_hz);
  }

  YamlMap nb = top.map("neighbor");
  c.skin_m = nb.positive("skin", 1e-3);
  // Optional and exact (a pair left out cannot touch): only the speed changes with it.
  c.prune_margin_m = nb.has("prune_margin") ? nb.positive("prune_margin") : 0.0;
  if (nb.has("prune_margin") && c.prune_margin_m > c.skin_m) {
    nb.fail("prune_margin", "expected at most neighbor.skin (" + std::to_string(c.skin_m) +
                                " m): the pruned list is taken from the Verlet list");
  }
  nb.finish();

  YamlMap out = top.map("output");
  c.output_every = out.integer("every", 1000);
  if (c.output_every <= 0) out.fail("every", "expected a positive integer");
  c.observe_every = out.integer("observe_every", std::min<std::int64_t>(100, c.output_every));
  if (c.observe_every <= 0) out.fail("observe_every", "expected a positive integer");
  c.track_energy = out.boolean("energy", true);
  c.write_trajectory = out.boolean("trajectory", true);
  if (out.has("snapshots")) parse_snapshots(out, c);
  out.finish();

  YamlMap stab = top.map("stability");
  c.max_overlap_ratio = stab.positive("max_overlap_ratio", 0.5);
  stab.finish();

  const std::int64_t seed = top.integer("seed", 1);
  if (seed < 0) top.fail("seed", "is negative, expected an integer >= 0");
  c.seed = static_cast<std::uint64_t>(seed);
  top.finish();
  return c;
}

DemConfig load_dem_config(const std::string& path) {
  const std::string text = io::read_input_text(path, "config file");
  const auto dir = std::filesystem::path(path).parent_path().string();
  return parse_dem_config(text, dir.empty() ? "." : dir);
}

}  // namespace vibro::config
