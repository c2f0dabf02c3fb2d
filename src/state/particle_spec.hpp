#pragma once
// One grain as an input lists it (scene.kind: particles, a particles CSV): id, position,
// velocity, angular velocity, radius and density, SI units.
#include <cstdint>

#include "core/vec3.hpp"

namespace vibro::inline state {

// |coordinate| of an initial position [m]: the apparatus is 0.1 m; a coordinate beyond 1 km is
// a unit error, and positions near 1e300 overflow the neighbour grid's extent.
inline constexpr double kMaxCoordinate_m = 1.0e3;

struct ParticleSpec {
  std::int64_t id = 0;
  Vec3 x, v, omega;
  double radius_m = 0.0;
  double density_kg_m3 = 0.0;
};

}  // namespace vibro::state
