#include "observe/output_units.hpp"

namespace vibro::observe {

namespace {

std::string lookup(const std::map<std::string, std::string>& table, const std::string& key) {
  const auto found = table.find(key);
  return found == table.end() ? std::string() : found->second;
}

}  // namespace

const std::map<std::string, std::string>& observable_units() {
  static const std::map<std::string, std::string> units = [] {
    std::map<std::string, std::string> u{
        {"kinetic_energy", "J"},
        {"kinetic_energy_translational", "J"},
        {"kinetic_energy_rotational", "J"},
        // K = (m / 2N) sum |v|^2: an energy per grain.
        {"granular_temperature", "J"},
        {"granular_temperature_container", "J"},
        {"wall_power", "W"},
        {"wall_power_grains", "W"},
        {"wall_displacement", "m"},
        {"contact_count", "1"},
        {"wall_contact_count", "1"},
        {"vane_omega", "deg s-1"},
        {"vane_angle", "deg"},
        {"vane_contact_torque", "N m"},
        {"lid_z", "m"},
        {"lid_velocity", "m s-1"},
        {"lid_contact_force", "N"},
        {"gravitational_energy", "J"},
        {"elastic_energy", "J"},
        {"work_gravity", "J"},
        {"work_pair_contacts", "J"},
        {"work_wall_contacts", "J"},
        {"work_walls_injected", "J"},
        {"dissipated_energy", "J"},
        {"work_body_contacts", "J"},
        {"work_body_external", "J"},
        {"ledger_residual", "J"},
    };
    // The averaged quantities' interval means (RunObservables::accumulate_step) in their units.
    for (const char* name : kAveragedSeries) u[std::string(name) + "_interval_mean"] = u.at(name);
    return u;
  }();
  return units;
}

std::string summary_unit(const std::string& key) {
  static const std::map<std::string, std::string> units{
      {"steps", "1"},
      {"time_s", "s"},
      {"particles", "1"},
      {"K", "J"},
      {"K_stderr", "J"},
      {"K_container", "J"},
      {"K_container_stderr", "J"},
      {"wall_power_mean", "W"},
      {"wall_power_grains_mean", "W"},
      {"contacts_mean", "1"},
      {"neighbor_builds", "1"},
      {"loop_wall_time_s", "s"},
      {"prepare_wall_time_s", "s"},
      {"loop_cpu_time_s", "s"},
      {"prepare_cpu_time_s", "s"},
      {"particle_steps_per_s", "s-1"},
      {"multithreaded_steps", "1"},
      {"work_walls_injected", "J"},
      {"dissipated_energy", "J"},
      {"ledger_max_relative_residual", "1"},
      {"measure_samples", "1"},
      {"gamma", "1"},
      {"pressure_pa", "Pa"},
      {"torque_n_m", "N m"},
      {"Kp", "J"},
      {"Kbar", "1"},
      {"Kbar_stderr", "1"},
      {"lid_z_mean", "m"},
      {"lid_z_stderr", "m"},
      {"lid_contact_force_mean", "N"},
      {"lid_weight", "N"},
      {"mean_omega_deg_s", "deg s-1"},
      {"mean_omega_stderr_deg_s", "deg s-1"},
      {"eta", "N m s deg-1"},
      {"eta_stderr", "N m s deg-1"},
      {"vane_moment_of_inertia", "kg m2"},
      {"vane_final_angle_deg", "deg"},
      {"packing_solid_fraction", "1"},
      {"packing_bed_height_m", "m"},
      {"packing_lid_z_m", "m"},
      {"packing_bed_top_m", "m"},
      {"packing_metrics_recorded", "1"},
      {"packing_preparation_known", "1"},
      {"packing_pour_shake_amplitude_m", "m"},
      {"packing_pour_shake_frequency_hz", "Hz"},
      {"packing_pour_shake_duration_s", "s"},
      {"packing_pour_shake_taper_s", "s"},
      {"packing_prepared_pressure_pa", "Pa"},
      // The adaptive window (observe/adaptive_window.hpp); its stopped_by is a string.
      {"adaptive_window", "1"},
      {"adaptive_cap_s", "s"},
      {"adaptive_stop_time_s", "s"},
      {"adaptive_fraction_steps", "1"},
      {"adaptive_checks", "1"},
      {"adaptive_t0_s", "s"},
      {"adaptive_K_target", "1"},
      {"adaptive_K_mean", "J"},
      {"adaptive_K_stderr", "J"},
      {"adaptive_K_rel_err", "1"},
      {"adaptive_K_n_eff", "1"},
      {"adaptive_K_t_eq_s", "s"},
      {"adaptive_omega_target", "1"},
      {"adaptive_omega_mean", "deg s-1"},
      {"adaptive_omega_stderr", "deg s-1"},
      {"adaptive_omega_rel_err", "1"},
      {"adaptive_omega_n_eff", "1"},
      {"adaptive_omega_t_eq_s", "s"},
  };
  return lookup(units, key);
}

std::string parameter_unit(const std::string& key) {
  static const std::map<std::string, std::string> units{
      {"material.kn", "Pa"},
      {"material.kt", "Pa"},
      {"material.gamma_n", "m-1 s-1"},
      {"material.gamma_t", "m-1 s-1"},
      {"material.mu", "1"},
      {"material.tangential_damping", "1"},
      {"time.dt", "s"},
      {"time.steps", "1"},
      {"time.transient", "s"},
      {"time.measure", "s"},
      {"time.adaptive.min_time", "s"},
      {"time.adaptive.check_every", "s"},
      {"time.adaptive.cap", "s"},
      {"time.adaptive.min_n_eff", "1"},
      {"time.adaptive.max_transient_fraction", "1"},
      {"time.adaptive.targets.K", "1"},
      {"time.adaptive.targets.omega", "1"},
      {"drive.amplitude", "m"},
      {"drive.frequency", "Hz"},
      {"drive.phase", "rad"},
      {"drive.offset", "m"},
      {"gravity.x", "m s-2"},
      {"gravity.y", "m s-2"},
      {"gravity.z", "m s-2"},
      {"neighbor.skin", "m"},
      {"scene.prepare.pour_shake.amplitude", "m"},
      {"scene.prepare.pour_shake.frequency", "Hz"},
      {"scene.prepare.pour_shake.duration", "s"},
      {"scene.prepare.pour_shake.taper", "s"},
      {"stability.max_overlap_ratio", "1"},
      {"output.every", "1"},
      {"output.observe_every", "1"},
      {"seed", "1"},
      {"walls", "1"},
      {"scene.radius", "m"},
      {"scene.density", "kg m-3"},
      {"scene.settle_time", "s"},
      {"scene.count", "1"},
      {"scene.amplitude", "m"},
      {"scene.frequency", "Hz"},
      {"scene.pressure", "Pa"},
      {"scene.torque", "N m"},
      {"scene.vane", "1"},
      {"scene.container.disk_radius", "m"},
      {"scene.container.cone_height", "m"},
      {"scene.container.radius", "m"},
      {"scene.container.height", "m"},
      {"scene.blade.radius", "m"},
      {"scene.blade.spacing", "m"},
      {"scene.blade.center_z", "m"},
      {"scene.blade.density", "kg m-3"},
      {"scene.blade.long", "1"},
      {"scene.blade.high", "1"},
      {"scene.lid.radius", "m"},
      {"scene.lid.gap", "m"},
      {"scene.lid.mass", "kg"},
      {"scene.lid.spacing", "m"},
      {"scene.lid.count_target", "1"},
      {"scene.lid.members", "1"},
      {"scene.lid.centred", "1"},
      {"scene.prepare.settle_time", "s"},
      {"scene.prepare.compact.amplitude", "m"},
      {"scene.prepare.compact.frequency", "Hz"},
      {"scene.prepare.compact.time", "s"},
      {"scene.prepare.rest_time", "s"},
      {"scene.prepare.lid_settle_time", "s"},
      {"scene.prepare.insertion.spacing", "m"},
      {"scene.container.friction", "1"},
  };
  return lookup(units, key);
}

}  // namespace vibro::observe
