#include "scenes/rheometer_packing_metrics.hpp"

#include <algorithm>
#include <numbers>

namespace vibro::scenes {

PreparationRecord preparation_of(const config::RheometerSpec& r) {
  PreparationRecord p;
  p.known = true;
  p.settle_time_s = r.settle_time_s;
  p.pour_shake_amplitude_m = r.pour_shake_amplitude_m;
  p.pour_shake_frequency_hz = r.pour_shake_frequency_hz;
  p.pour_shake_duration_s = r.pour_shake_duration_s;
  p.pour_shake_taper_s = r.pour_shake_taper_s;
  p.compact_amplitude_m = r.compact_amplitude_m;
  p.compact_frequency_hz = r.compact_frequency_hz;
  p.compact_time_s = r.compact_time_s;
  p.rest_time_s = r.rest_time_s;
  p.lid_settle_time_s = r.lid_settle_time_s;
  if (r.lattice_insertion) p.lattice_spacing_m = r.lattice_spacing_m;
  return p;
}

double rheometer_container_volume_below(const config::RheometerSpec& r, double z_m) {
  if (!(z_m > 0.0)) return 0.0;
  const double pi = std::numbers::pi;
  const double hc = r.cone_height_m, r0 = r.disk_radius_m, R = r.container_radius_m;
  // Frustum from radius r0 at z = 0 to r(z) = r0 + (R - r0) z / hc: pi z (r0^2 + r0 r + r^2) / 3.
  const double z_cone = std::min(z_m, hc);
  const double rz = r0 + (R - r0) * z_cone / hc;
  const double funnel = pi * z_cone * (r0 * r0 + r0 * rz + rz * rz) / 3.0;
  const double cylinder = z_m > hc ? pi * R * R * (z_m - hc) : 0.0;
  return funnel + cylinder;
}

double lid_underside_z(const config::RheometerSpec& r, double lid_z_m, bool plate) {
  return plate ? lid_z_m : lid_z_m - r.lid_radius_m;
}

PackingMetrics measure_packing(const config::RheometerSpec& r, const ParticleState& grains,
                               double lid_z_m, bool plate) {
  PackingMetrics m;
  double volume = 0.0, top = -1e300;
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const double a = grains.radius[i];
    volume += 4.0 / 3.0 * std::numbers::pi * a * a * a;
    top = std::max(top, grains.x[i].z() + a);
  }
  m.grain_volume_m3 = volume;
  m.bed_top_m = grains.size() ? top : PackingMetrics::kUnknown;
  m.lid_z_m = lid_z_m;
  m.bed_height_m = lid_underside_z(r, lid_z_m, plate);
  const double vc = rheometer_container_volume_below(r, m.bed_height_m);
  m.solid_fraction = vc > 0.0 ? volume / vc : PackingMetrics::kUnknown;
  return m;
}

}  // namespace vibro::scenes
