#pragma once
// The inside of a vertical cylinder of radius R about (cx, cy), between zmin and zmax (ends
// open). The closest point is clamped to [zmin, zmax], so below zmin a grain sees the bottom rim:
// the distance to the finite face is exact and the force stays continuous where the cylinder
// meets a cone. With infinite bounds this is LAMMPS' `zcylinder`.
#include <cmath>

#include "geometry/wall_contact.hpp"

namespace vibro::inline geometry {

struct Cylinder {
  double radius;
  double cx = 0.0, cy = 0.0;
  double zmin = -1e30, zmax = 1e30;

  // Distance from the axis [m].
  double axial_distance(const Vec3& x) const { return std::hypot(x.x() - cx, x.y() - cy); }

  // Returns false only for a grain on the axis (no defined normal).
  bool contact(const Vec3& x, double z_shift, WallContact& c) const {
    const double z = x.z() - z_shift;
    const double dz = z < zmin ? z - zmin : (z > zmax ? z - zmax : 0.0);
    const double dx = x.x() - cx, dy = x.y() - cy;
    const double rho = std::sqrt(dx * dx + dy * dy);
    if (rho == 0.0) return false;
    const double gap = radius - rho;  // positive inside
    // LAMMPS zcylinder: delta = -(gap/rho) (dx, dy, 0), pointing from the wall into the grain.
    c.delta = Vec3(-gap / rho * dx, -gap / rho * dy, dz);
    c.rsq = c.delta.squaredNorm();
    c.curvature_radius = (rho < radius) ? -2.0 * radius : 2.0 * radius;
    return true;
  }
};

}  // namespace vibro::geometry
