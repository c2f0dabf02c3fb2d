#pragma once
// What a wall reports about a grain near it: the vector from the wall's closest point to the grain
// centre, and the wall's radius of curvature there in LAMMPS's convention (0 for flat walls,
// -2 x the local circle radius for the inside of a cylinder or cone, as `fix wall/gran` and the
// cylinder/cone regions pass it). The contact's reduced radius is then
// R* = r rwall / (rwall + r), or r for a flat wall.
#include "core/vec3.hpp"

namespace vibro::inline geometry {

struct WallContact {
  Vec3 delta = Vec3::Zero();      // grain centre minus closest wall point [m]
  double rsq = 0.0;               // |delta|^2 [m^2]
  double curvature_radius = 0.0;  // rwall [m], 0 = flat
};

inline double wall_reduced_radius(double grain_radius, double curvature_radius) {
  if (curvature_radius == 0.0) return grain_radius;
  return grain_radius * curvature_radius / (curvature_radius + grain_radius);
}

}  // namespace vibro::geometry
