#pragma once
// An infinite plane through `point` with unit `normal`; grains live on the normal's side.
#include "geometry/wall_contact.hpp"

namespace vibro::inline geometry {

struct Plane {
  Vec3 point;
  Vec3 normal;  // unit

  // Signed distance of x from the plane along the normal [m].
  double signed_distance(const Vec3& x) const { return (x - point).dot(normal); }

  // Contact data for a grain at x; `z_shift` translates the wall along z (the drive).
  WallContact contact(const Vec3& x, double z_shift) const {
    Vec3 p = point;
    p.z() += z_shift;
    const double dist = (x - p).dot(normal);
    WallContact c;
    c.delta = dist * normal;
    c.rsq = dist * dist;
    return c;
  }
};

}  // namespace vibro::geometry
