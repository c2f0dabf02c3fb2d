#pragma once
// A prepared rheometer packing on disk: the free grains as a particles CSV
// (io/particles_csv.hpp) and a YAML sidecar `<csv>.geometry.yaml` with the geometry it was
// prepared in and the bodies' state (lid height and velocity, vane angle). Reading it for a
// config of another geometry is refused with InputError naming the first differing key.
#include <string>

#include "engine/particle_state.hpp"
#include "io/dem_config.hpp"

namespace vibro {

struct RheometerPacking {
  ParticleState grains;  // free grains only
  double lid_z_m = 0.0;
  double lid_vz_m_s = 0.0;
  double vane_angle_rad = 0.0;
};

std::string packing_sidecar_path(const std::string& csv_path);
void write_rheometer_packing(const std::string& csv_path, const io::RheometerSpec& spec,
                             const RheometerPacking& packing);
RheometerPacking read_rheometer_packing(const std::string& csv_path,
                                        const io::RheometerSpec& spec);

}  // namespace vibro
