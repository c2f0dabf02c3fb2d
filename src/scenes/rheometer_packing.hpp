#pragma once
// A prepared rheometer packing on disk: the free grains as a particles CSV
// (io/particles_csv.hpp) and a YAML sidecar `<csv>.geometry.yaml` with the geometry it was
// prepared in, the bodies' state (lid height and velocity, vane angle), how it was prepared
// (prepared_with: the scene.prepare keys) and how dense it is (packing: solid fraction, bed and
// lid height; scenes/rheometer_packing_metrics.hpp). Reading it for a config of another geometry
// is refused with InputError naming the first differing key. A sidecar written before the
// record existed still loads: its metrics are computed on load from the grains and the lid,
// and its preparation is unknown.
#include <limits>
#include <string>

#include "config/dem_config.hpp"
#include "scenes/rheometer_packing_metrics.hpp"
#include "state/particle_state.hpp"

namespace vibro::scenes {

struct RheometerPacking {
  ParticleState grains;  // free grains only
  double lid_z_m = 0.0;
  double lid_vz_m_s = 0.0;
  double vane_angle_rad = 0.0;
  PackingMetrics metrics;
  bool metrics_recorded = false;  // read from the sidecar (true) or computed on load (false)
  PreparationRecord preparation;
  // The lid pressure the packing was prepared under [Pa] (NaN: not recorded).
  double prepared_pressure_pa = std::numeric_limits<double>::quiet_NaN();
};

std::string packing_sidecar_path(const std::string& csv_path);
void write_rheometer_packing(const std::string& csv_path, const config::RheometerSpec& spec,
                             const RheometerPacking& packing);
RheometerPacking read_rheometer_packing(const std::string& csv_path,
                                        const config::RheometerSpec& spec);

}  // namespace vibro::scenes
