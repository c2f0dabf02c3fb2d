// The scene section of a DEM config: its kind, walls and grains (or the rheometer's apparatus).
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "config/dem_config_sections.hpp"
#include "config/yaml_document.hpp"
#include "core/errors.hpp"
#include "io/particles_csv.hpp"

namespace vibro::config::sections {

namespace {

// Refuses a grain count above kMaxGrains (the insertion and neighbour grids are O(count)).
std::int64_t bounded_count(YamlMap& m, const std::string& key, std::int64_t count) {
  if (count <= 0 || count > kMaxGrains) {
    m.fail(key, "is " + std::to_string(count) + ", expected an integer in [1, " +
                    std::to_string(kMaxGrains) + "]");
  }
  return count;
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
  if (scene.has("save_packing")) {
    // A packing that is read is not prepared: there would be nothing new to save, and the
    // key was silently ignored.
    if (scene.has("packing")) {
      scene.fail("save_packing",
                 "is given together with 'scene.packing' (a packing read from a file is not "
                 "prepared, so nothing would be saved), expected one of the two");
    }
    r.save_packing_path = resolve(scene.text("save_packing"), base_dir);
  }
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
  r.lid_model = lid_model_named(lid.choice("model", {"spheres", "plate", "none"}, "spheres"));
  if (r.lid_model == LidModel::kPlate) {
    // The plate is one analytic surface: a member count or radius would be silently ignored.
    for (const char* key : {"count", "radius"}) {
      if (lid.has(key)) {
        lid.fail(key,
                 "applies to the glued-sphere lid only; scene.lid.model is 'plate' (a "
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
  YamlMap insertion = prep.map("insertion");
  r.lattice_insertion = insertion.choice("kind", {"random", "lattice"}, "random") == "lattice";
  if (!r.lattice_insertion && insertion.has("spacing")) {
    insertion.fail("spacing", "applies to kind: lattice only; remove it or set kind: lattice");
  }
  r.lattice_spacing_m = insertion.positive("spacing", 2.1 * r.radius_m);
  if (r.lattice_insertion && !(r.lattice_spacing_m >= 2.0 * r.radius_m)) {
    insertion.fail("spacing", "is below the grain diameter (" + std::to_string(2.0 * r.radius_m) +
                                  " m): neighbouring nodes would overlap");
  }
  insertion.finish();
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

}  // namespace

void parse_scene(YamlMap scene, const std::string& base_dir, DemConfig& c) {
  c.kind = scene_kind_named(scene.choice("kind", {"particles", "shaken_box", "rheometer"}));
  if (c.kind == SceneKind::kRheometer) {
    parse_rheometer(scene, base_dir, c.rheo);
    scene.finish();
    return;
  }
  if (scene.has("walls")) {
    const YAML::Node walls = scene.raw("walls");
    if (!walls.IsSequence()) scene.fail("walls", "is " + describe(walls) + ", expected a list");
    for (std::size_t i = 0; i < walls.size(); ++i) {
      c.walls.push_back(
          parse_wall(YamlMap(walls[i], scene.key_path("walls") + "[" + std::to_string(i) + "]")));
    }
  }
  if (c.kind == SceneKind::kParticles) {
    c.overlap_tolerance = scene.non_negative("overlap_tolerance", 0.02);
    const bool inline_list = scene.has("particles");
    const bool file = scene.has("particles_file");
    if (inline_list == file) {
      scene.fail("particles", "give exactly one of 'particles' (a list) or 'particles_file'");
    }
    if (file) {
      std::filesystem::path p(scene.text("particles_file"));
      if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
      c.particles_path = p.string();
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
        throw InputError("config key '" + name + ".density' is " + std::to_string(p.density_kg_m3) +
                         ", expected a positive number");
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

}  // namespace vibro::config::sections
