#pragma once
// A flat disk of given radius (one-sided: grains on the normal's side). The closest point is the
// projection onto the disk's plane, clamped to the rim, so a grain near the rim sees the edge
// (continuous force across the rim).
#include <cmath>

#include "geometry/wall_contact.hpp"

namespace vibro::inline geometry {

struct Disk {
  Vec3 center;
  Vec3 normal;  // unit
  double radius;

  bool contact(const Vec3& x, double z_shift, WallContact& c) const {
    Vec3 o = center;
    o.z() += z_shift;
    const Vec3 rel = x - o;
    const double h = rel.dot(normal);
    if (h < 0.0) return false;  // behind the disk: one-sided
    Vec3 in_plane = rel - h * normal;
    const double s = in_plane.norm();
    if (s > radius) in_plane *= radius / s;
    c.delta = rel - in_plane;
    c.rsq = c.delta.squaredNorm();
    c.curvature_radius = 0.0;
    return true;
  }
};

}  // namespace vibro::geometry
