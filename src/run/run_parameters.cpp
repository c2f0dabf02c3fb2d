#include "run/run_parameters.hpp"

#include <charconv>

#include "bodies/vertical_slider.hpp"
#include "observe/output_units.hpp"
#include "scenes/rheometer.hpp"

namespace vibro::run {

ResolvedParameters resolved_parameters(const config::DemConfig& c) {
  std::map<std::string, std::string> s{
      {"scene.kind", config::scene_kind_name(c.kind)},
      {"drive.velocity",
       c.drive.velocity == WallVelocity::kAnalytic ? "analytic" : "backward_difference"},
      {"units", "SI"}};
  std::map<std::string, double> d{{"material.kn", c.material.kn},
                                  {"material.kt", c.material.kt},
                                  {"material.gamma_n", c.material.gamma_n},
                                  {"material.gamma_t", c.material.gamma_t},
                                  {"material.mu", c.material.mu},
                                  {"time.dt", c.dt_s},
                                  {"drive.amplitude", c.drive.amplitude_m},
                                  {"drive.frequency", c.drive.frequency_hz},
                                  {"drive.phase", c.drive.phase_rad},
                                  {"drive.offset", c.drive.offset_m},
                                  {"gravity.x", c.gravity.x()},
                                  {"gravity.y", c.gravity.y()},
                                  {"gravity.z", c.gravity.z()},
                                  {"neighbor.skin", c.skin_m},
                                  {"stability.max_overlap_ratio", c.max_overlap_ratio}};
  std::map<std::string, std::int64_t> i{
      {"time.steps", c.steps},
      {"output.every", c.output_every},
      {"output.observe_every", c.observe_every},
      {"seed", static_cast<std::int64_t>(c.seed)},
      {"material.tangential_damping", c.material.tangential_damping ? 1 : 0},
      {"walls", static_cast<std::int64_t>(c.walls.size())}};
  if (c.adaptive.enabled) {
    // Only with time.adaptive: a fixed-window run's /parameters stay as they were.
    const config::AdaptiveWindowSpec& a = c.adaptive;
    d["time.adaptive.min_time"] = a.min_time_s;
    d["time.adaptive.check_every"] = a.check_every_s;
    d["time.adaptive.cap"] = a.cap_s;
    d["time.adaptive.min_n_eff"] = a.min_n_eff;
    d["time.adaptive.max_transient_fraction"] = a.max_transient_fraction;
    // The run's targets (a quantity it does not record is none).
    if (a.target_k > 0.0) d["time.adaptive.targets.K"] = a.target_k;
    if (a.target_omega > 0.0) d["time.adaptive.targets.omega"] = a.target_omega;
  }
  if (c.kind == config::SceneKind::kShakenBox) {
    d["scene.radius"] = c.box.radius_m;
    d["scene.density"] = c.box.density_kg_m3;
    d["scene.settle_time"] = c.box.settle_time_s;
    i["scene.count"] = c.box.count;
  }
  if (c.kind == config::SceneKind::kRheometer) {
    // Every assumed dimension of the apparatus is recorded with the value used.
    const config::RheometerSpec& r = c.rheo;
    s["scene.lid.model"] = config::lid_model_name(r.lid_model);
    s["scene.packing"] = r.packing_path;
    d["scene.amplitude"] = r.amplitude_m;
    d["scene.frequency"] = r.frequency_hz;
    d["scene.pressure"] = r.pressure_pa;
    d["scene.torque"] = r.torque_n_m;
    d["scene.radius"] = r.radius_m;
    d["scene.density"] = r.density_kg_m3;
    d["scene.container.disk_radius"] = r.disk_radius_m;
    d["scene.container.cone_height"] = r.cone_height_m;
    d["scene.container.radius"] = r.container_radius_m;
    d["scene.container.height"] = r.container_height_m;
    d["scene.blade.radius"] = r.vane_radius_m;
    d["scene.blade.spacing"] = r.vane_spacing_m;
    d["scene.blade.center_z"] = r.vane_center_z_m;
    d["scene.blade.density"] = r.vane_density_kg_m3;
    d["scene.lid.radius"] = r.lid_radius_m;
    d["scene.lid.gap"] = r.lid_gap_m;
    d["scene.lid.mass"] = scenes::rheometer_lid_mass(r, c.gravity);
    d["scene.prepare.settle_time"] = r.settle_time_s;
    d["scene.prepare.pour_shake.amplitude"] = r.pour_shake_amplitude_m;
    d["scene.prepare.pour_shake.frequency"] = r.pour_shake_frequency_hz;
    d["scene.prepare.pour_shake.duration"] = r.pour_shake_duration_s;
    d["scene.prepare.pour_shake.taper"] = r.pour_shake_taper_s;
    d["scene.prepare.compact.amplitude"] = r.compact_amplitude_m;
    d["scene.prepare.compact.frequency"] = r.compact_frequency_hz;
    d["scene.prepare.compact.time"] = r.compact_time_s;
    d["scene.prepare.rest_time"] = r.rest_time_s;
    d["scene.prepare.lid_settle_time"] = r.lid_settle_time_s;
    // How the bed was made and what its walls do: a run's file says it, not only its YAML.
    i["scene.container.friction"] = r.wall_friction ? 1 : 0;
    s["scene.prepare.insertion.kind"] = r.lattice_insertion ? "lattice" : "random";
    if (r.lattice_insertion) d["scene.prepare.insertion.spacing"] = r.lattice_spacing_m;
    if (!c.adaptive.enabled) {
      d["time.transient"] = r.transient_s;
      d["time.measure"] = r.measure_s;
    }
    i["scene.count"] = r.count;
    i["scene.vane"] = r.vane ? 1 : 0;
    i["scene.blade.long"] = r.vane_long;
    i["scene.blade.high"] = r.vane_high;
    i["scene.lid.count_target"] = r.lid_count;
    // The lattice actually used (the count closest to the target, see bodies/vertical_slider).
    const LidLattice lattice =
        VerticalSlider::square_lattice(r.container_radius_m - r.lid_radius_m, r.lid_count);
    d["scene.lid.spacing"] = lattice.spacing_m;
    i["scene.lid.members"] = static_cast<std::int64_t>(lattice.offsets_m.size());
    i["scene.lid.centred"] = lattice.centred ? 1 : 0;
  }
  return {s, d, i};
}

void record_parameters(io::H5mdWriter& w, const config::DemConfig& c) {
  const ResolvedParameters r = resolved_parameters(c);
  std::map<std::string, std::string> units;
  for (const auto& [key, value] : r.d) units[key] = observe::parameter_unit(key);
  for (const auto& [key, value] : r.i) units[key] = observe::parameter_unit(key);
  std::erase_if(units, [](const auto& entry) { return entry.second.empty(); });
  w.write_parameters(c.yaml_text, r.s, r.d, r.i, units);
}

std::map<std::string, std::string> flat_parameters(const config::DemConfig& c) {
  const ResolvedParameters r = resolved_parameters(c);
  std::map<std::string, std::string> flat = r.s;
  // Shortest round-trip text: equal text means equal bits, and it reads as given (2.5e-4).
  auto exact = [](double v) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
  };
  for (const auto& [k, v] : r.d) flat[k] = exact(v);
  for (const auto& [k, v] : r.i) flat[k] = std::to_string(v);
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "[" + text.
  std::string snaps = "[";
  for (double t : c.snapshot_times_s) {
    if (snaps.size() > 1) snaps += " ";
    snaps += exact(t);
  }
  snaps += "]";
  flat["output.snapshots"] = snaps;
  flat["output.energy"] = c.track_energy ? "true" : "false";
  flat["output.trajectory"] = c.write_trajectory ? "true" : "false";
  return flat;
}

}  // namespace vibro::run
