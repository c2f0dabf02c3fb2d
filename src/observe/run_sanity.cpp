#include "observe/run_sanity.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"

namespace vibro::observe {

SanityLimits sanity_limits(const config::DemConfig& c, const ParticleState& p,
                           const std::vector<std::size_t>& grains, double t_s) {
  SanityLimits l;
  double fastest = 0.0;
  for (std::size_t i : grains) fastest = std::max(fastest, p.v[i].norm());
  const double wall_speed = 2.0 * std::numbers::pi * c.drive.frequency_hz * c.drive.amplitude_m;
  l.reference_speed_m_s = std::max({c.max_impact_velocity_m_s, fastest, wall_speed});
  l.gravity_m_s2 = c.gravity.norm();
  l.start_time_s = t_s;
  if (c.kind == config::SceneKind::kRheometer) {
    const config::RheometerSpec& r = c.rheo;
    // Grains fill the container up to its height; the lid is dropped a gap above the highest
    // grain; the walls move by A. A few radii beyond that is outside by any reading.
    const double margin = 4.0 * std::max(r.radius_m, r.lid_radius_m) + r.lid_gap_m + r.amplitude_m;
    l.boxed = true;
    l.box_radius_m = r.container_radius_m + margin;
    l.box_zmin_m = -margin;
    l.box_zmax_m = r.container_height_m + margin;
  }
  return l;
}

void check_sanity(const SanityLimits& l, const ParticleState& p,
                  const std::vector<std::size_t>& grains, std::int64_t step, double t_s,
                  std::optional<double> lid_z_m) {
  const double cap =
      10.0 * l.reference_speed_m_s + l.gravity_m_s2 * std::max(0.0, t_s - l.start_time_s);
  const double cap_sq = cap * cap;
  auto where = [&](std::ostringstream& s) {
    s << " at step " << step << " (t = " << t_s << " s): the run is unstable (a drive, damping "
      << "or time step the integration does not resolve)";
  };
  for (std::size_t i : grains) {
    const double v_sq = p.v[i].squaredNorm();
    // The negated comparison also catches NaN.
    if (!(v_sq <= cap_sq)) {
      std::ostringstream s;
      s << "grain " << p.id[i] << " moves at " << std::sqrt(v_sq)
        << " m/s, above the runaway bound 10 v_ref + |g| t = " << cap
        << " m/s (v_ref = " << l.reference_speed_m_s << " m/s)";
      where(s);
      throw RuntimeFailure(s.str());
    }
    if (l.boxed) {
      const Vec3& x = p.x[i];
      const double rho = std::hypot(x.x(), x.y());
      if (!(rho <= l.box_radius_m && x.z() >= l.box_zmin_m && x.z() <= l.box_zmax_m)) {
        std::ostringstream s;
        s << "grain " << p.id[i] << " at (" << x.x() << ", " << x.y() << ", " << x.z()
          << ") m has left the container (r <= " << l.box_radius_m << " m, z in [" << l.box_zmin_m
          << ", " << l.box_zmax_m << "] m)";
        where(s);
        throw RuntimeFailure(s.str());
      }
    }
  }
  if (l.boxed && lid_z_m && !(*lid_z_m >= l.box_zmin_m && *lid_z_m <= l.box_zmax_m)) {
    std::ostringstream s;
    s << "the lid is at z = " << *lid_z_m << " m, outside the container (z in [" << l.box_zmin_m
      << ", " << l.box_zmax_m << "] m)";
    where(s);
    throw RuntimeFailure(s.str());
  }
}

void check_vane_speed(double omega_rad_s, double tip_radius_m, double max_impact_velocity_m_s,
                      std::int64_t step, double t_s) {
  const double tip = std::abs(omega_rad_s) * tip_radius_m;
  if (!(tip <= max_impact_velocity_m_s)) {
    std::ostringstream s;
    s << "the vane's tip speed |Omega| r_tip = " << tip << " m/s (Omega = " << omega_rad_s
      << " rad/s, r_tip = " << tip_radius_m << " m) at step " << step << " (t = " << t_s
      << " s) exceeds time.max_impact_velocity = " << max_impact_velocity_m_s
      << " m/s (the speed dt is checked for): the vane spins up without bound (a torque the bed "
         "cannot hold), so <Omega> and eta would be meaningless; lower scene.torque";
    throw RuntimeFailure(s.str());
  }
}

void check_lid_load(double mean_force_n, double weight_n, std::size_t samples, double lid_z_m,
                    double lid_vz_m_s, double t0_s, const std::string& t0_what) {
  if (samples == 0 || !(weight_n > 0.0)) return;
  const double ratio = mean_force_n / weight_n;
  if (!(ratio >= kLidLoadMinRatio)) {
    const bool fixed = t0_what == "time.transient";
    std::ostringstream s;
    s << "the lid does not rest on the grains when the measuring window starts (t0 = " << t0_what
      << " = " << t0_s << " s): over the transient the grains carried a mean force " << mean_force_n
      << " N of its weight " << weight_n << " N (" << ratio << ", expected at least "
      << kLidLoadMinRatio << "; the mean of " << samples
      << " samples from t = 0 s on); the lid is at z = " << lid_z_m << " m";
    if (std::isfinite(lid_vz_m_s)) s << " moving at vz = " << lid_vz_m_s << " m/s";
    s << ", still falling or bouncing, so the window would measure no confined bed: use a longer "
      << (fixed ? "time.transient" : "time.adaptive.min_time")
      << " or scene.prepare.lid_settle_time (or a packing whose lid has settled)";
    throw RuntimeFailure(s.str());
  }
}

}  // namespace vibro::observe
