#pragma once
// How dense a prepared rheometer packing is, and how it was prepared (docs/packing.md).
//   bed height h  = the underside of the lid resting on the grains: the sphere lid's member
//                   centres minus their radius, or the plate's z (its underside);
//   V_c(h)        = the container's volume below h: the funnel (a frustum from the floor disk's
//                   radius at z = 0 to R at the cone height) plus the cylinder above it;
//   phi           = (sum of the grains' volumes) / V_c(h).
// The vane's volume is not subtracted (its 40 spheres hold at most 1.3e-6 m^3, under 1 % of
// V_c at the seed's bed height), so phi of a packing poured around the vane reads slightly low.
#include <cmath>
#include <limits>

#include "config/dem_config.hpp"
#include "state/particle_state.hpp"

namespace vibro::scenes {

struct PackingMetrics {
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  double solid_fraction = kUnknown;
  double bed_height_m = kUnknown;  // lid underside
  double lid_z_m = kUnknown;       // the lid's coordinate as the packing stores it
  double bed_top_m = kUnknown;     // top of the highest grain
  double grain_volume_m3 = kUnknown;
};

// The preparation protocol's parameters (scene.prepare.*), as recorded with a packing. Packings
// written before the record existed carry none: known = false, every value NaN.
struct PreparationRecord {
  bool known = false;
  double settle_time_s = PackingMetrics::kUnknown;
  double pour_shake_amplitude_m = PackingMetrics::kUnknown;
  double pour_shake_frequency_hz = PackingMetrics::kUnknown;
  double pour_shake_duration_s = PackingMetrics::kUnknown;
  double pour_shake_taper_s = PackingMetrics::kUnknown;
  double compact_amplitude_m = PackingMetrics::kUnknown;
  double compact_frequency_hz = PackingMetrics::kUnknown;
  double compact_time_s = PackingMetrics::kUnknown;
  double rest_time_s = PackingMetrics::kUnknown;
  double lid_settle_time_s = PackingMetrics::kUnknown;
  // scene.prepare.insertion: {kind: lattice, spacing}: the lattice spacing [m]; NaN for the
  // default random insertion (whose sidecars carry no insertion line).
  double lattice_spacing_m = PackingMetrics::kUnknown;
};

PreparationRecord preparation_of(const config::RheometerSpec& r);

// V_c(z): the container's inner volume below height z [m^3] (0 below the floor).
double rheometer_container_volume_below(const config::RheometerSpec& r, double z_m);

// The lid's underside from the coordinate a packing stores: plate z is the underside, the
// sphere lid's z its members' centres. `plate` says which lid the packing settled under.
double lid_underside_z(const config::RheometerSpec& r, double lid_z_m, bool plate);

// The metrics of a packing: free grains and the lid it settled under at lid_z_m.
PackingMetrics measure_packing(const config::RheometerSpec& r, const ParticleState& grains,
                               double lid_z_m, bool plate);

}  // namespace vibro::scenes
