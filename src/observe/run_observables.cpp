#include "observe/run_observables.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"
#include "observe/kinetic_sums.hpp"
#include "observe/output_units.hpp"

namespace vibro::observe {

namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

// The averages' places in the fixed order of RunObservables::kAverages.
enum Average : std::size_t {
  kKLab,
  kKContainer,
  kWallPower,
  kContacts,
  kOmegaDeg,
  kLidZ,
  kLidForce,
  kWallPowerGrains,
};

static_assert(kAveragedSeries.size() == RunObservables::kAverages);

}  // namespace

RunObservables::RunObservables(const config::DemConfig& config, const scenes::Scene& scene)
    : config_(config), sim_(*scene.sim), vane_(scene.vane), lid_(scene.lid) {
  const Simulation& sim = sim_;
  const ParticleState& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (sim.body_of(i) < 0) grains_.push_back(i);
  }
  n_ = static_cast<double>(grains_.size());
  for (std::size_t i : grains_) grain_mass_kg_ += p.mass[i];
  grains_contiguous_ = grains_.empty() || grains_.back() - grains_.front() + 1 == grains_.size();
  adaptive_ = config.adaptive.enabled;
  t_measure_start_s_ =
      config.kind == config::SceneKind::kRheometer && !adaptive_ ? config.rheo.transient_s : 0.0;
  sanity_ = sanity_limits(config, p, grains_, sim.time());
  if (vane_) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const int b = sim.body_of(i);
      if (b >= 0 && sim.bodies()[static_cast<std::size_t>(b)] == vane_) {
        vane_tip_radius_m_ =
            std::max(vane_tip_radius_m_, std::hypot(p.x[i].x(), p.x[i].y()) + p.radius[i]);
      }
    }
  }
  // A resumed run past t0 was checked by the process that crossed it; an adaptive run is checked
  // at its end, when its t0 is known (start_window_at).
  lid_load_checked_ = adaptive_ || sim.time() >= t_measure_start_s_ - 0.5 * sim.dt();
}

void RunObservables::sample(ObservableSink& out) {
  const Simulation& sim = sim_;
  const ParticleState& p = sim.particles();
  const std::int64_t s = sim.step_count();
  const double t = sim.time();
  check_sanity(sanity_, p, grains_, s, t, lid_ ? std::optional<double>(lid_->z()) : std::nullopt);
  if (vane_) {
    check_vane_speed(vane_->angular_velocity(), vane_tip_radius_m_, config_.max_impact_velocity_m_s,
                     s, t);
  }
  const bool in_window = t >= t_measure_start_s_ - 0.5 * sim.dt();
  if (lid_ && !in_window) {
    lid_force_sum_ += lid_->contact_force_z();
    ++lid_force_samples_;
  }
  if (lid_ && in_window && !lid_load_checked_) {
    lid_load_checked_ = true;
    check_lid_load(
        lid_force_samples_ > 0 ? lid_force_sum_ / static_cast<double>(lid_force_samples_) : 0.0,
        -lid_->weight_z(), static_cast<std::size_t>(lid_force_samples_), lid_->z(), lid_->vz(),
        t_measure_start_s_, "time.transient");
  }
  double ke_t = 0.0, ke_r = 0.0;
  for (std::size_t i : grains_) {
    ke_t += 0.5 * p.mass[i] * p.v[i].squaredNorm();
    ke_r += 0.5 * kSphereInertiaFactor * p.mass[i] * p.radius[i] * p.radius[i] *
            p.omega[i].squaredNorm();
  }
  // Container frame: subtract the moving walls' velocity (vertical) from each grain.
  const double vw = sim.wall_velocity();
  double ke_c = 0.0;
  for (std::size_t i : grains_) {
    Vec3 rel = p.v[i];
    rel.z() -= vw;
    ke_c += 0.5 * p.mass[i] * rel.squaredNorm();
  }
  const double k_inst = ke_t / n_;
  sample_interval_means(out, s, t);
  out.observable("kinetic_energy", s, t, ke_t + ke_r);
  out.observable("kinetic_energy_translational", s, t, ke_t);
  out.observable("kinetic_energy_rotational", s, t, ke_r);
  out.observable("granular_temperature", s, t, k_inst);
  out.observable("granular_temperature_container", s, t, ke_c / n_);
  out.observable("wall_power", s, t, sim.wall_power());
  // The seed's wall power (its w_d times N): the wall contacts' power on the grains.
  out.observable("wall_power_grains", s, t, sim.wall_power_on_grains());
  out.observable("wall_displacement", s, t, sim.wall_shift());
  out.observable("contact_count", s, t, sim.contact_count());
  out.observable("wall_contact_count", s, t, sim.wall_contact_count());
  if (vane_) {
    out.observable("vane_omega", s, t, kDegPerRad * vane_->angular_velocity());
    out.observable("vane_angle", s, t, kDegPerRad * vane_->angle());
    out.observable("vane_contact_torque", s, t, vane_->contact_torque());
  }
  if (lid_) {
    out.observable("lid_z", s, t, lid_->z());
    out.observable("lid_velocity", s, t, lid_->vz());
    out.observable("lid_contact_force", s, t, lid_->contact_force_z());
  }
  if (config_.track_energy) sample_energy_terms(out, s, t);
}

std::array<double, RunObservables::kAverages> RunObservables::averaged_values_now() const {
  const Simulation& sim = sim_;
  const ParticleState& p = sim.particles();
  KineticSums sums;
  if (grains_contiguous_) {
    // The grains are one block of the arrays (the rheometer's: the bodies' members follow them).
    const std::size_t first = grains_.empty() ? 0 : grains_.front();
    sums = kinetic_sums(p.v.data()->data() + 3 * first, p.mass.data() + first, grains_.size());
  } else {
    for (std::size_t i : grains_) {
      sums.m_v2 += p.mass[i] * p.v[i].squaredNorm();
      sums.m_vz += p.mass[i] * p.v[i].z();
    }
  }
  const double ke_t = 0.5 * sums.m_v2;
  // Container frame, sum (m/2) |v - v_w e_z|^2 expanded: the walls move along z only.
  const double vw = sim.wall_velocity();
  const double ke_c = ke_t - vw * sums.m_vz + 0.5 * vw * vw * grain_mass_kg_;
  std::array<double, kAverages> a{};
  a[kKLab] = ke_t / n_;
  a[kKContainer] = ke_c / n_;
  a[kWallPower] = sim.wall_power();
  a[kContacts] = sim.contact_count();
  a[kWallPowerGrains] = sim.wall_power_on_grains();
  if (vane_) a[kOmegaDeg] = kDegPerRad * vane_->angular_velocity();
  if (lid_) {
    a[kLidZ] = lid_->z();
    a[kLidForce] = lid_->contact_force_z();
  }
  return a;
}

void RunObservables::accumulate_step() {
  const std::array<double, kAverages> now = averaged_values_now();
  for (std::size_t a = 0; a < kAverages; ++a) interval_.sum[a] += now[a];
  ++interval_.steps;
}

void RunObservables::sample_interval_means(ObservableSink& out, std::int64_t s, double t) {
  std::array<double, kAverages> mean{};
  if (interval_.steps > 0) {
    for (std::size_t a = 0; a < kAverages; ++a) {
      mean[a] = interval_.sum[a] / static_cast<double>(interval_.steps);
    }
  } else {
    mean = averaged_values_now();  // the run's first sample: no interval before it
  }
  // The interval (t - steps dt, t] counts if it starts inside the window (half a step of slack
  // for the clock's rounding): the window's average is then over its own steps only.
  const double start = t - static_cast<double>(interval_.steps) * sim_.dt();
  const bool in_window = start >= t_measure_start_s_ - 0.5 * sim_.dt();
  for (std::size_t a = 0; a < kAverages; ++a) {
    if ((a == kOmegaDeg && !vane_) || ((a == kLidZ || a == kLidForce) && !lid_)) continue;
    out.observable(std::string(kAveragedSeries[a]) + "_interval_mean", s, t, mean[a]);
    if (in_window) averages_[a].add(mean[a]);
  }
  interval_ = IntervalSums{};
}

void RunObservables::sample_energy_terms(ObservableSink& out, std::int64_t s, double t) {
  const Simulation& sim = sim_;
  const EnergyLedger& L = sim.ledger();
  const double el = sim.elastic_energy();
  out.observable("gravitational_energy", s, t, sim.gravitational_energy());
  out.observable("elastic_energy", s, t, el);
  out.observable("work_gravity", s, t, L.work_gravity);
  out.observable("work_pair_contacts", s, t, L.work_pair);
  out.observable("work_wall_contacts", s, t, L.work_wall_contact);
  out.observable("work_walls_injected", s, t, L.work_walls_injected);
  out.observable("dissipated_energy", s, t, L.dissipated(el));
  out.observable("work_body_contacts", s, t, L.work_body_contacts);
  out.observable("work_body_external", s, t, L.work_body_external);
  // Exact discrete identity: change of kinetic energy (grains and bodies) = works of all
  // forces and loads.
  const double ke_all = sim.kinetic_energy_translational() + sim.kinetic_energy_rotational();
  const double residual = (ke_all - L.kinetic_initial) - L.kinetic_change_from_works();
  out.observable("ledger_residual", s, t, residual);
  const double scale =
      std::max(std::abs(L.work_gravity) + std::abs(L.work_pair) + std::abs(L.work_wall_contact) +
                   std::abs(L.work_body_contacts) + std::abs(L.work_body_external),
               1e-300);
  max_ledger_residual_ = std::max(max_ledger_residual_, std::abs(residual) / scale);
}

std::vector<io::SnapshotScalar> RunObservables::snapshot_scalars() const {
  std::vector<io::SnapshotScalar> scalars;
  if (vane_) {
    // In degrees, as the series /observables/vane_angle and vane_omega (the seed's unit).
    scalars.push_back({"vane_angle", "deg", kDegPerRad * vane_->angle()});
    scalars.push_back({"vane_omega", "deg s-1", kDegPerRad * vane_->angular_velocity()});
  }
  if (lid_) {
    scalars.push_back({"lid_z", "m", lid_->z()});
    scalars.push_back({"lid_velocity", "m s-1", lid_->vz()});
  }
  return scalars;
}

std::vector<std::vector<double>> RunObservables::accumulator_samples() const {
  std::vector<std::vector<double>> out;
  for (const auto& a : averages_) out.push_back(a.samples());
  return out;
}

void RunObservables::restore(const std::vector<std::vector<double>>& samples,
                             double max_ledger_residual, const std::string& ckpt_path,
                             const LidLoad& lid_load, const IntervalSums& interval) {
  if (samples.size() != kAverages) {
    throw InputError("checkpoint '" + ckpt_path + "' is corrupt: it has " +
                     std::to_string(samples.size()) + " accumulators, expected " +
                     std::to_string(kAverages));
  }
  for (std::size_t a = 0; a < kAverages; ++a) averages_[a] = TimeAverage(samples[a]);
  for (double v : interval.sum) {
    if (!std::isfinite(v)) {
      throw InputError("checkpoint '" + ckpt_path +
                       "' is corrupt: a sum of the current observing interval is not finite");
    }
  }
  if (interval.steps < 0 || interval.steps > config_.observe_every) {
    throw InputError("checkpoint '" + ckpt_path + "' is corrupt: its observing interval has " +
                     std::to_string(interval.steps) + " steps, expected 0 to " +
                     std::to_string(config_.observe_every));
  }
  interval_ = interval;
  max_ledger_residual_ = max_ledger_residual;
  if (!std::isfinite(lid_load.force_sum_n)) {
    throw InputError("checkpoint '" + ckpt_path +
                     "' is corrupt: the lid's load over the transient is not finite");
  }
  lid_force_sum_ = lid_load.force_sum_n;
  lid_force_samples_ = lid_load.samples;
}

std::span<const double> RunObservables::adaptive_series(const std::string& quantity) const {
  if (quantity == "K") return averages_[kKLab].samples();
  if (quantity == "omega" && vane_) return averages_[kOmegaDeg].samples();
  throw InputError("adaptive window: this run records no series for the target '" + quantity + "'");
}

void RunObservables::start_window_at(std::size_t first_sample) {
  if (lid_ && first_sample > 0) {
    // The fixed window's check at t0, over the detected transient [0, t0).
    const std::vector<double>& f = averages_[kLidForce].samples();
    const std::size_t n = std::min(first_sample, f.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += f[i];
    const double t0_s =
        static_cast<double>(static_cast<std::int64_t>(n) * config_.observe_every) * sim_.dt();
    // The lid's height at t0 (its velocity is not kept).
    const std::vector<double>& z = averages_[kLidZ].samples();
    const double z_t0 = n < z.size() ? z[n] : lid_->z();
    check_lid_load(n > 0 ? sum / static_cast<double>(n) : 0.0, -lid_->weight_z(), n, z_t0,
                   std::nan(""), t0_s, "the adaptive window's detected transient");
  }
  for (TimeAverage& a : averages_) {
    const std::vector<double>& x = a.samples();
    a = TimeAverage(std::vector<double>(
        x.begin() + static_cast<std::ptrdiff_t>(std::min(first_sample, x.size())), x.end()));
  }
}

namespace {

// <Omega>'s window in two halves (time_average.hpp, halves_drift): /summary gets
// omega_drift_sigma; a drift beyond kDriftWarnSigma is a warning on stderr (the error bar
// understates the uncertainty), and a vane spinning up (the second half's mean above twice the
// first's, same sign, the drift significant) ends the run with exit 1: eta = T / <Omega> would be
// a number without a meaning. Healthy runs: |sigma| < 1 (examples/rheometer_short.yaml, shortened).
void check_window_drift(const std::vector<double>& omega_deg_s, std::map<std::string, double>& v) {
  constexpr double kDriftWarnSigma = 5.0;
  const HalvesDrift d = halves_drift(omega_deg_s);
  v["omega_drift_sigma"] = d.sigma;
  if (!(std::abs(d.sigma) > kDriftWarnSigma)) return;
  std::ostringstream s;
  s << "the vane's rate drifts over the window: its halves average " << d.first_mean << " and "
    << d.second_mean << " deg/s, " << d.sigma << " standard errors apart (more than "
    << kDriftWarnSigma << ")";
  const bool spin_up =
      d.first_mean * d.second_mean > 0.0 && std::abs(d.second_mean) > 2.0 * std::abs(d.first_mean);
  if (spin_up) {
    throw RuntimeFailure(s.str() +
                         ": the vane spins up without bound (a torque the bed cannot "
                         "hold), so <Omega> and eta would be meaningless; lower "
                         "scene.torque or lengthen time.transient");
  }
  std::cerr << "vibro: warning: " << s.str()
            << ": <Omega> is not steady, its error bar understates the uncertainty "
               "(omega_drift_sigma in /summary)\n";
}

}  // namespace

void RunObservables::add_summary(std::map<std::string, double>& v) const {
  const TimeAverage& k_lab = averages_[kKLab];
  v["K"] = k_lab.mean();
  v["K_stderr"] = k_lab.standard_error();
  v["K_container"] = averages_[kKContainer].mean();
  v["K_container_stderr"] = averages_[kKContainer].standard_error();
  v["wall_power_mean"] = averages_[kWallPower].mean();
  v["wall_power_grains_mean"] = averages_[kWallPowerGrains].mean();
  v["contacts_mean"] = averages_[kContacts].mean();
  if (config_.track_energy) {
    v["work_walls_injected"] = sim_.ledger().work_walls_injected;
    v["dissipated_energy"] = sim_.dissipated_energy();
    v["ledger_max_relative_residual"] = max_ledger_residual_;
  }
  if (config_.kind != config::SceneKind::kRheometer) return;
  const config::RheometerSpec& r = config_.rheo;
  v["measure_samples"] = static_cast<double>(k_lab.count());
  v["gamma"] = config_.drive.gamma(config_.gravity.norm());
  v["pressure_pa"] = r.pressure_pa;
  v["torque_n_m"] = r.torque_n_m;
  // Kp = p pi r^3: the confinement's energy scale (seed, Sec. III).
  const double kp = r.pressure_pa * std::numbers::pi * r.radius_m * r.radius_m * r.radius_m;
  v["Kp"] = kp;
  v["Kbar"] = v["K"] / kp;
  v["Kbar_stderr"] = v["K_stderr"] / kp;
  if (lid_) {
    v["lid_z_mean"] = averages_[kLidZ].mean();
    v["lid_z_stderr"] = averages_[kLidZ].standard_error();
    v["lid_contact_force_mean"] = averages_[kLidForce].mean();
    v["lid_weight"] = -lid_->weight_z();
  }
  if (vane_) {
    const double mean = averages_[kOmegaDeg].mean();
    const double se = averages_[kOmegaDeg].standard_error();
    v["mean_omega_deg_s"] = mean;
    v["mean_omega_stderr_deg_s"] = se;
    // eta = T / |<Omega>| in N m s / deg (the seed's unit); first-order error propagation.
    v["eta"] = r.torque_n_m / std::abs(mean);
    v["eta_stderr"] = v["eta"] * se / std::abs(mean);
    check_window_drift(averages_[kOmegaDeg].samples(), v);
    v["vane_moment_of_inertia"] = vane_->moment_of_inertia();
    v["vane_final_angle_deg"] = kDegPerRad * vane_->angle();
  }
}

}  // namespace vibro::observe
