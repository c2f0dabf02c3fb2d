#pragma once
// The inside of a cone frustum about a vertical axis: radius r_bottom at z_bottom to r_top at
// z_top, end faces open. The closest wall point is found in the half-plane through the axis and
// the grain, on the generating segment (clamped to its ends), as LAMMPS' cone region does; the
// curvature radius passed to the contact is -2 x the local circle radius at that point.
#include <algorithm>
#include <cmath>

#include "geometry/wall_contact.hpp"

namespace vibro::inline geometry {

struct Cone {
  double r_bottom, r_top;
  double z_bottom, z_top;
  double cx = 0.0, cy = 0.0;

  double radius_at(double z) const {
    return r_bottom + (z - z_bottom) * (r_top - r_bottom) / (z_top - z_bottom);
  }

  bool contact(const Vec3& x, double z_shift, WallContact& c) const {
    const double dx = x.x() - cx, dy = x.y() - cy;
    const double z = x.z() - z_shift;
    const double rho = std::sqrt(dx * dx + dy * dy);
    if (rho == 0.0) return false;
    // Segment from (r_bottom, z_bottom) to (r_top, z_top) in the (rho, z) half-plane.
    const double sr = r_top - r_bottom, sz = z_top - z_bottom;
    double t = ((rho - r_bottom) * sr + (z - z_bottom) * sz) / (sr * sr + sz * sz);
    t = std::clamp(t, 0.0, 1.0);
    const double rho_w = r_bottom + t * sr;
    const double z_w = z_bottom + t * sz;
    c.delta = Vec3(dx - dx / rho * rho_w, dy - dy / rho * rho_w, z - z_w);
    c.rsq = c.delta.squaredNorm();
    c.curvature_radius = -2.0 * rho_w;
    return true;
  }

  // True when x is inside the frustum's volume (between the end planes, within the surface).
  bool encloses(const Vec3& x) const {
    if (x.z() < z_bottom || x.z() > z_top) return false;
    return std::hypot(x.x() - cx, x.y() - cy) < radius_at(x.z());
  }
};

}  // namespace vibro::geometry
