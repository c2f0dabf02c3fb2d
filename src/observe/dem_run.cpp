#include "observe/dem_run.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>
#include <type_traits>
#include <vector>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/h5md_writer.hpp"
#include "io/particles_csv.hpp"
#include "observe/time_average.hpp"
#include "scenes/rheometer.hpp"
#include "scenes/scene_builder.hpp"
#include "vibro/version.hpp"

namespace vibro {

namespace {

using Clock = std::chrono::steady_clock;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string host_name() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

void record_parameters(io::H5mdWriter& w, const io::DemConfig& c) {
  std::map<std::string, std::string> s{{"scene.kind", c.kind},
                                       {"drive.velocity", c.drive.velocity ==
                                                                  WallVelocity::kAnalytic
                                                              ? "analytic"
                                                              : "backward_difference"},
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
  std::map<std::string, std::int64_t> i{{"time.steps", c.steps},
                                        {"output.every", c.output_every},
                                        {"output.observe_every", c.observe_every},
                                        {"seed", static_cast<std::int64_t>(c.seed)},
                                        {"material.tangential_damping",
                                         c.material.tangential_damping ? 1 : 0},
                                        {"walls", static_cast<std::int64_t>(c.walls.size())}};
  if (c.kind == "shaken_box") {
    d["scene.radius"] = c.box.radius_m;
    d["scene.density"] = c.box.density_kg_m3;
    d["scene.settle_time"] = c.box.settle_time_s;
    i["scene.count"] = c.box.count;
  }
  if (c.kind == "rheometer") {
    // Every assumed dimension of the apparatus is recorded with the value used.
    const io::RheometerSpec& r = c.rheo;
    s["scene.lid.model"] = r.lid_model;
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
    d["scene.lid.mass"] = rheometer_lid_mass(r, c.gravity);
    d["scene.prepare.settle_time"] = r.settle_time_s;
    d["scene.prepare.compact.amplitude"] = r.compact_amplitude_m;
    d["scene.prepare.compact.frequency"] = r.compact_frequency_hz;
    d["scene.prepare.compact.time"] = r.compact_time_s;
    d["scene.prepare.rest_time"] = r.rest_time_s;
    d["scene.prepare.lid_settle_time"] = r.lid_settle_time_s;
    d["time.transient"] = r.transient_s;
    d["time.measure"] = r.measure_s;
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
  w.write_parameters(c.yaml_text, s, d, i);
}

class ProgressLine {
 public:
  ProgressLine(bool enabled, std::int64_t total) : enabled_(enabled), total_(total) {}
  void update(std::int64_t step, double t_s, Clock::time_point start) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(500) && step != total_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const double rate = elapsed > 0 ? static_cast<double>(step) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - step) / rate : 0.0;
    std::cerr << "\rstep " << step << "/" << total_ << "  t = " << std::setprecision(4) << t_s
              << " s  " << std::setprecision(3) << rate << " steps/s  ETA "
              << std::setprecision(3) << eta << " s   " << std::flush;
    if (step == total_) std::cerr << "\n";
  }

 private:
  bool enabled_;
  std::int64_t total_;
  Clock::time_point last_{};
};

}  // namespace

DemRunSummary run_dem(const io::DemConfig& config, const DemRunOptions& options) {
  io::check_output_path_writable(options.out_path);
  if (!options.final_state_csv.empty()) io::check_output_path_writable(options.final_state_csv);
  const auto start = Clock::now();
  const std::string start_utc = utc_now();

  auto sim = build_scene(
      config,
      [&](const std::string& phase, double frac) {
        if (options.progress_to_terminal) {
          std::cerr << "\r" << phase << " " << std::setprecision(3) << 100.0 * frac << " %   "
                    << std::flush;
        }
      },
      options.threads);
  if (options.progress_to_terminal) std::cerr << "\r";
  const double prepare_s = std::chrono::duration<double>(Clock::now() - start).count();

  io::H5mdWriter writer(options.out_path, "vibro", kGitDescribe);
  record_parameters(writer, config);
  const ParticleState& p = sim->particles();

  // Grains are the particles that belong to no body (vane and lid members are not grains).
  std::vector<std::size_t> grains;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (sim->body_of(i) < 0) grains.push_back(i);
  }
  const double n = static_cast<double>(grains.size());
  // /particles/grains holds the free grains only; the bodies' state is in /observables.
  auto grains_of = [&](const auto& all) {
    std::remove_cvref_t<decltype(all)> out;
    out.reserve(grains.size());
    for (std::size_t i : grains) out.push_back(all[i]);
    return out;
  };
  writer.write_static_particle_data(grains_of(p.radius), grains_of(p.mass));
  const bool has_bodies = !sim->bodies().empty();
  const bool rheometer = config.kind == "rheometer";
  const auto vane = find_vane(*sim);
  const auto lid = find_lid(*sim);
  // Averages run over the measurement window [t0, t0 + T] for the rheometer, else the whole run.
  const double t_measure_start = rheometer ? config.rheo.transient_s : 0.0;
  TimeAverage k_lab, k_container, power, contacts, omega_deg, lid_z, lid_force;
  double max_ledger_residual = 0.0;
  constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

  auto observe = [&]() {
    const std::int64_t s = sim->step_count();
    const double t = sim->time();
    double ke_t = 0.0, ke_r = 0.0;
    for (std::size_t i : grains) {
      ke_t += 0.5 * p.mass[i] * p.v[i].squaredNorm();
      ke_r += 0.5 * kSphereInertiaFactor * p.mass[i] * p.radius[i] * p.radius[i] *
              p.omega[i].squaredNorm();
    }
    // Container frame: subtract the moving walls' velocity (vertical) from each grain.
    const double vw = sim->wall_velocity();
    double ke_c = 0.0;
    for (std::size_t i : grains) {
      Vec3 rel = p.v[i];
      rel.z() -= vw;
      ke_c += 0.5 * p.mass[i] * rel.squaredNorm();
    }
    const double k_inst = ke_t / n;
    // Half a step of slack so that the sample at t0 counts despite the clock's rounding.
    if (t >= t_measure_start - 0.5 * sim->dt()) {
      k_lab.add(k_inst);
      k_container.add(ke_c / n);
      power.add(sim->wall_power());
      contacts.add(sim->contact_count());
      if (vane) omega_deg.add(kDegPerRad * vane->angular_velocity());
      if (lid) {
        lid_z.add(lid->z());
        lid_force.add(lid->contact_force_z());
      }
    }
    writer.append_observable("kinetic_energy", s, t, ke_t + ke_r);
    writer.append_observable("kinetic_energy_translational", s, t, ke_t);
    writer.append_observable("kinetic_energy_rotational", s, t, ke_r);
    writer.append_observable("granular_temperature", s, t, k_inst);
    writer.append_observable("granular_temperature_container", s, t, ke_c / n);
    writer.append_observable("wall_power", s, t, sim->wall_power());
    writer.append_observable("wall_displacement", s, t, sim->wall_shift());
    writer.append_observable("contact_count", s, t, sim->contact_count());
    writer.append_observable("wall_contact_count", s, t, sim->wall_contact_count());
    if (vane) {
      writer.append_observable("vane_omega", s, t, kDegPerRad * vane->angular_velocity());
      writer.append_observable("vane_angle", s, t, kDegPerRad * vane->angle());
      writer.append_observable("vane_contact_torque", s, t, vane->contact_torque());
    }
    if (lid) {
      writer.append_observable("lid_z", s, t, lid->z());
      writer.append_observable("lid_velocity", s, t, lid->vz());
      writer.append_observable("lid_contact_force", s, t, lid->contact_force_z());
    }
    if (config.track_energy) {
      const EnergyLedger& L = sim->ledger();
      const double el = sim->elastic_energy();
      writer.append_observable("gravitational_energy", s, t, sim->gravitational_energy());
      writer.append_observable("elastic_energy", s, t, el);
      writer.append_observable("work_gravity", s, t, L.work_gravity);
      writer.append_observable("work_pair_contacts", s, t, L.work_pair);
      writer.append_observable("work_wall_contacts", s, t, L.work_wall_contact);
      writer.append_observable("work_walls_injected", s, t, L.work_walls_injected);
      writer.append_observable("dissipated_energy", s, t, L.dissipated(el));
      writer.append_observable("work_body_contacts", s, t, L.work_body_contacts);
      writer.append_observable("work_body_external", s, t, L.work_body_external);
      // Exact discrete identity: change of kinetic energy (grains and bodies) = works of all
      // forces and loads.
      const double ke_all =
          sim->kinetic_energy_translational() + sim->kinetic_energy_rotational();
      const double residual = (ke_all - L.kinetic_initial) - L.kinetic_change_from_works();
      writer.append_observable("ledger_residual", s, t, residual);
      const double scale =
          std::max(std::abs(L.work_gravity) + std::abs(L.work_pair) + std::abs(L.work_wall_contact) +
                       std::abs(L.work_body_contacts) + std::abs(L.work_body_external),
                   1e-300);
      max_ledger_residual = std::max(max_ledger_residual, std::abs(residual) / scale);
    }
  };
  auto frame = [&]() {
    if (!config.write_trajectory) return;
    if (has_bodies) {
      writer.append_frame(sim->step_count(), sim->time(), grains_of(p.x), grains_of(p.v),
                          grains_of(p.omega));
    } else {
      writer.append_frame(sim->step_count(), sim->time(), p.x, p.v, p.omega);
    }
  };

  observe();
  frame();
  ProgressLine progress(options.progress_to_terminal, config.steps);
  const auto loop_start = Clock::now();
  for (std::int64_t k = 1; k <= config.steps; ++k) {
    sim->step();
    if (k % config.observe_every == 0) observe();
    if (k % config.output_every == 0) frame();
    if ((k & 255) == 0 || k == config.steps) progress.update(k, sim->time(), loop_start);
  }
  const double loop_s = std::chrono::duration<double>(Clock::now() - loop_start).count();

  DemRunSummary summary;
  auto& v = summary.values;
  v["steps"] = static_cast<double>(config.steps);
  v["time_s"] = sim->time();
  v["particles"] = n;
  v["K"] = k_lab.mean();
  v["K_stderr"] = k_lab.standard_error();
  v["K_container"] = k_container.mean();
  v["K_container_stderr"] = k_container.standard_error();
  v["wall_power_mean"] = power.mean();
  v["contacts_mean"] = contacts.mean();
  v["neighbor_builds"] = static_cast<double>(sim->neighbor_builds());
  v["loop_wall_time_s"] = loop_s;
  v["prepare_wall_time_s"] = prepare_s;  // scene building: pouring and settling included
  v["particle_steps_per_s"] = loop_s > 0 ? n * static_cast<double>(config.steps) / loop_s : 0.0;
  if (config.track_energy) {
    v["work_walls_injected"] = sim->ledger().work_walls_injected;
    v["dissipated_energy"] = sim->dissipated_energy();
    v["ledger_max_relative_residual"] = max_ledger_residual;
  }
  if (rheometer) {
    const io::RheometerSpec& r = config.rheo;
    v["measure_samples"] = static_cast<double>(k_lab.count());
    v["gamma"] = config.drive.gamma(config.gravity.norm());
    v["pressure_pa"] = r.pressure_pa;
    v["torque_n_m"] = r.torque_n_m;
    // Kp = p pi r^3: the confinement's energy scale (seed, Sec. III).
    const double kp = r.pressure_pa * std::numbers::pi * r.radius_m * r.radius_m * r.radius_m;
    v["Kp"] = kp;
    v["Kbar"] = v["K"] / kp;
    v["Kbar_stderr"] = v["K_stderr"] / kp;
    if (lid) {
      v["lid_z_mean"] = lid_z.mean();
      v["lid_z_stderr"] = lid_z.standard_error();
      v["lid_contact_force_mean"] = lid_force.mean();
      v["lid_weight"] = -lid->weight_z();
    }
    if (vane) {
      const double mean = omega_deg.mean();
      const double se = omega_deg.standard_error();
      v["mean_omega_deg_s"] = mean;
      v["mean_omega_stderr_deg_s"] = se;
      // eta = T / |<Omega>| in N m s / deg (the seed's unit); first-order error propagation.
      v["eta"] = r.torque_n_m / std::abs(mean);
      v["eta_stderr"] = v["eta"] * se / std::abs(mean);
      v["vane_moment_of_inertia"] = vane->moment_of_inertia();
      v["vane_final_angle_deg"] = kDegPerRad * vane->angle();
    }
  }
  writer.write_summary(v, {{"scene", config.kind}});
  io::Provenance prov;
  prov.git_describe = kGitDescribe;
  prov.dirty = std::string(kGitDescribe).find("dirty") != std::string::npos;
  prov.compiler = kCompiler;
  prov.build_flags = kBuildFlags;
  prov.threads = options.threads;
  prov.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  prov.hostname = host_name();
  prov.start_time_utc = start_utc;
  writer.write_provenance(prov);
  if (!options.final_state_csv.empty()) io::write_particles_csv(options.final_state_csv, p);
  writer.finalize();
  return summary;
}

}  // namespace vibro
