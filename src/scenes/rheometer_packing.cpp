#include "scenes/rheometer_packing.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>

#include "config/yaml_document.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/particles_csv.hpp"

namespace vibro::scenes {

namespace {

// The geometry a packing depends on, as (key, value) in a fixed order.
std::vector<std::pair<std::string, double>> geometry_of(const config::RheometerSpec& r) {
  return {{"count", static_cast<double>(r.count)},
          {"radius", r.radius_m},
          {"density", r.density_kg_m3},
          {"container.disk_radius", r.disk_radius_m},
          {"container.cone_height", r.cone_height_m},
          {"container.radius", r.container_radius_m},
          {"container.height", r.container_height_m},
          {"vane", r.vane ? 1.0 : 0.0},
          {"blade.long", r.vane_long},
          {"blade.high", r.vane_high},
          {"blade.radius", r.vane_radius_m},
          {"blade.spacing", r.vane_spacing_m},
          {"blade.center_z", r.vane_center_z_m},
          {"lid.count", r.lid_count},
          {"lid.radius", r.lid_radius_m}};
}

// The lid a packing was settled under: the plate's z is its underside, the sphere lid's its
// members' centres, so a packing does not carry over between them. `none` settles under spheres.
std::string settled_under(const config::RheometerSpec& r) {
  return r.lid_model == config::LidModel::kPlate ? "plate" : "spheres";
}

}  // namespace

std::string packing_sidecar_path(const std::string& csv_path) {
  return csv_path + ".geometry.yaml";
}

void write_rheometer_packing(const std::string& csv_path, const config::RheometerSpec& spec,
                             const RheometerPacking& packing) {
  io::write_particles_csv(csv_path, packing.grains);
  io::AtomicOutputFile out(packing_sidecar_path(csv_path));
  auto& s = out.stream();
  s << std::setprecision(17);
  s << "# vibro rheometer packing: the geometry it was prepared in (scene.* keys, SI units)\n"
    << "# and the bodies' state; the grains are in "
    << std::filesystem::path(csv_path).filename().string() << "\n";
  s << "geometry:\n";
  for (const auto& [k, v] : geometry_of(spec)) s << "  " << k << ": " << v << "\n";
  s << "  lid.model: " << settled_under(spec) << "\n";
  const PreparationRecord& pr = packing.preparation;
  s << "prepared_with:\n  pressure: " << spec.pressure_pa << "\n";
  if (pr.known) {
    s << "  settle_time: " << pr.settle_time_s << "\n";
    // Written only for a lattice-born bed, so a default packing's sidecar is unchanged.
    if (std::isfinite(pr.lattice_spacing_m)) {
      s << "  insertion: {kind: lattice, spacing: " << pr.lattice_spacing_m << "}\n";
    }
    s << "  pour_shake: {amplitude: " << pr.pour_shake_amplitude_m
      << ", frequency: " << pr.pour_shake_frequency_hz << ", duration: " << pr.pour_shake_duration_s
      << ", taper: " << pr.pour_shake_taper_s
      << "}\n  compact: {amplitude: " << pr.compact_amplitude_m
      << ", frequency: " << pr.compact_frequency_hz << ", time: " << pr.compact_time_s
      << "}\n  rest_time: " << pr.rest_time_s << "\n  lid_settle_time: " << pr.lid_settle_time_s
      << "\n";
  }
  const PackingMetrics& m = packing.metrics;
  s << "# solid_fraction = grain volume / container volume (funnel included) below bed_height,\n"
    << "# the lid's underside; bed_top = top of the highest grain (docs/packing.md)\n"
    << "packing:\n  solid_fraction: " << m.solid_fraction << "\n  bed_height: " << m.bed_height_m
    << "\n  lid_z: " << m.lid_z_m << "\n  bed_top: " << m.bed_top_m
    << "\n  grain_volume: " << m.grain_volume_m3 << "\n";
  s << "state:\n  lid_z: " << packing.lid_z_m << "\n  lid_vz: " << packing.lid_vz_m_s
    << "\n  vane_angle: " << packing.vane_angle_rad << "\n";
  out.commit();
}

namespace {

// A finite number at `key` of the map `n` of the sidecar `side`, or an InputError naming both.
double sidecar_number(const std::string& side, const YAML::Node& n, const std::string& key) {
  double v = 0.0;
  try {
    if (!n.IsMap() || !n[key] || !n[key].IsScalar()) throw InputError("");
    v = n[key].as<double>();
  } catch (const std::exception&) {
    throw InputError("packing sidecar '" + side + "': key '" + key +
                     "' is missing or not a number");
  }
  if (!std::isfinite(v)) {
    throw InputError("packing sidecar '" + side + "': key '" + key + "' is '" + n[key].Scalar() +
                     "', expected a finite number");
  }
  return v;
}

// A packing is only valid in the geometry it was prepared in.
void check_packing_geometry(const std::string& side, const std::string& csv_path,
                            const YAML::Node& geo, const config::RheometerSpec& spec) {
  auto number = [&](const YAML::Node& n, const std::string& key) {
    return sidecar_number(side, n, key);
  };
  for (const auto& [k, want] : geometry_of(spec)) {
    const double have = number(geo, k);
    // Written with 17 digits, so a value from the same config reads back exactly; the
    // tolerance only forgives decimal spellings of the same number in the config.
    if (std::fabs(have - want) > 1e-12 * std::max(std::fabs(want), 1e-300)) {
      std::ostringstream s;
      s << "config key 'scene.packing' is '" << csv_path << "': it was prepared with " << k << " = "
        << have << ", but this config has scene." << k << " = " << want
        << "; a packing is only valid in the geometry it was prepared in";
      throw InputError(s.str());
    }
  }
}

// The lid the packing was settled under, which must be this config's.
std::string check_packing_lid(const std::string& side, const std::string& csv_path,
                              const YAML::Node& geo, const config::RheometerSpec& spec) {
  // Sidecars from before the plate lid have no lid.model: they were settled under spheres.
  std::string have_lid = "spheres";
  if (geo && geo["lid.model"]) {
    try {
      have_lid = geo["lid.model"].as<std::string>();
    } catch (const YAML::Exception&) {
      throw InputError("packing sidecar '" + side + "': key 'lid.model' is not a string");
    }
  }
  if (have_lid != settled_under(spec)) {
    throw InputError("config key 'scene.lid.model' is '" + config::lid_model_name(spec.lid_model) +
                     "', but the packing '" + csv_path + "' was settled under the " + have_lid +
                     " lid; prepare a packing with this lid model");
  }
  return have_lid;
}

// The lid's state at the end of the preparation, bounded to a settled lid in the container.
void read_packing_state(const std::string& side, const YAML::Node& st,
                        const config::RheometerSpec& spec, RheometerPacking& out) {
  auto number = [&](const YAML::Node& n, const std::string& key) {
    return sidecar_number(side, n, key);
  };
  out.lid_z_m = number(st, "lid_z");
  out.lid_vz_m_s = number(st, "lid_vz");
  out.vane_angle_rad = number(st, "vane_angle");
  // The lid rests on the bed inside the container; anything else is a corrupt sidecar (a lid
  // far away would fall for ever, one below the floor would start inside the grains).
  // The lid is dropped just above the highest grain (at most the container's height) with a
  // gap, so it starts below height + gap + a few radii.
  const double lid_top =
      spec.container_height_m + spec.lid_gap_m + 4.0 * std::max(spec.radius_m, spec.lid_radius_m);
  if (!(out.lid_z_m > 0.0 && out.lid_z_m < lid_top)) {
    std::ostringstream s;
    s << "packing sidecar '" << side << "': key 'lid_z' is " << out.lid_z_m
      << " m, expected a height inside the container (0, " << lid_top << ") m";
    throw InputError(s.str());
  }
  if (!(std::fabs(out.lid_vz_m_s) <= 1.0)) {
    std::ostringstream s;
    s << "packing sidecar '" << side << "': key 'lid_vz' is " << out.lid_vz_m_s
      << " m/s, expected a settled lid (|lid_vz| <= 1 m/s)";
    throw InputError(s.str());
  }
}

// The grains of the CSV: the configured count, each inside the container's bounding box.
void read_packing_grains(const std::string& csv_path, const config::RheometerSpec& spec,
                         RheometerPacking& out) {
  const auto list = io::read_particles_csv(csv_path);
  if (static_cast<std::int64_t>(list.size()) != spec.count) {
    throw InputError("packing '" + csv_path + "' holds " + std::to_string(list.size()) +
                     " grains, expected scene.count = " + std::to_string(spec.count));
  }
  for (const auto& p : list) {
    // Inside the container's bounding box (a corrupted row would start outside every wall).
    const double rho = std::hypot(p.x.x(), p.x.y());
    if (!(rho <= spec.container_radius_m && p.x.z() >= -p.radius_m &&
          p.x.z() <= spec.container_height_m)) {
      std::ostringstream s;
      s << "packing '" << csv_path << "': grain " << p.id << " at (" << p.x.x() << ", " << p.x.y()
        << ", " << p.x.z() << ") m lies outside the container (radius " << spec.container_radius_m
        << " m, height " << spec.container_height_m << " m)";
      throw InputError(s.str());
    }
    const double m =
        p.density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * p.radius_m * p.radius_m * p.radius_m;
    out.grains.add(p.id, p.x, p.v, p.omega, p.radius_m, m);
  }
}

// The packing metrics and the preparation it was made with, as recorded (or measured on load
// for a sidecar from before the record).
void read_packing_record(const std::string& side, const YAML::Node& root,
                         const config::RheometerSpec& spec, bool plate, RheometerPacking& out) {
  auto number = [&](const YAML::Node& n, const std::string& key) {
    return sidecar_number(side, n, key);
  };
  const YAML::Node rec = root["packing"];
  if (rec) {
    out.metrics.solid_fraction = number(rec, "solid_fraction");
    out.metrics.bed_height_m = number(rec, "bed_height");
    out.metrics.lid_z_m = number(rec, "lid_z");
    out.metrics.bed_top_m = number(rec, "bed_top");
    out.metrics.grain_volume_m3 = number(rec, "grain_volume");
    out.metrics_recorded = true;
  } else {
    out.metrics = measure_packing(spec, out.grains, out.lid_z_m, plate);
  }
  const YAML::Node prep = root["prepared_with"];
  // Only a record (the lid pressure of the preparation), but a sidecar holds finite numbers.
  if (prep && prep["pressure"]) out.prepared_pressure_pa = number(prep, "pressure");
  if (prep && prep["pour_shake"]) {
    PreparationRecord& pr = out.preparation;
    pr.known = true;
    pr.settle_time_s = number(prep, "settle_time");
    pr.pour_shake_amplitude_m = number(prep["pour_shake"], "amplitude");
    pr.pour_shake_frequency_hz = number(prep["pour_shake"], "frequency");
    pr.pour_shake_duration_s = number(prep["pour_shake"], "duration");
    pr.pour_shake_taper_s = number(prep["pour_shake"], "taper");
    pr.compact_amplitude_m = number(prep["compact"], "amplitude");
    pr.compact_frequency_hz = number(prep["compact"], "frequency");
    pr.compact_time_s = number(prep["compact"], "time");
    pr.rest_time_s = number(prep, "rest_time");
    pr.lid_settle_time_s = number(prep, "lid_settle_time");
    if (prep["insertion"]) pr.lattice_spacing_m = number(prep["insertion"], "spacing");
  }
}

}  // namespace

RheometerPacking read_rheometer_packing(const std::string& csv_path,
                                        const config::RheometerSpec& spec) {
  const std::string side = packing_sidecar_path(csv_path);
  if (!std::filesystem::exists(side)) {
    throw InputError("config key 'scene.packing' is '" + csv_path + "': its geometry sidecar '" +
                     side + "' is missing, expected a packing written by the rheometer scene");
  }
  const YAML::Node root = config::load_one_yaml_document(
      io::read_input_text(side, "packing sidecar", io::kMaxConfigBytes),
      "packing sidecar '" + side + "'");
  if (!root.IsMap()) {
    throw InputError("packing sidecar '" + side + "': expected a map with geometry and state");
  }
  const YAML::Node geo = root["geometry"];
  check_packing_geometry(side, csv_path, geo, spec);
  const std::string have_lid = check_packing_lid(side, csv_path, geo, spec);
  RheometerPacking out;
  read_packing_state(side, root["state"], spec, out);
  read_packing_grains(csv_path, spec, out);
  read_packing_record(side, root, spec, have_lid == "plate", out);
  return out;
}

}  // namespace vibro::scenes
