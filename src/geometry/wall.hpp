#pragma once
// A wall of the container: one of the analytic surfaces, optionally moving with the drive.
// A std::variant keeps the per-contact dispatch a switch, not a virtual call.
#include <string>
#include <variant>

#include "geometry/cone.hpp"
#include "geometry/cylinder.hpp"
#include "geometry/disk.hpp"
#include "geometry/plane.hpp"

namespace vibro::inline geometry {

using WallShape = std::variant<Plane, Cylinder, Cone, Disk>;

struct Wall {
  WallShape shape;
  bool moving = false;  // follows the drive dz(t)
  // false: the wall exerts normal forces only (no friction, no tangential damping, no torque),
  // the variant the seed uses to measure the walls' power input (its Appendix B).
  bool tangential = true;
  std::string name;  // for messages ("walls[2] (cone)")

  // Fills `c` for a grain at x with the wall shifted by z_shift; false if the wall is not seen.
  bool contact(const Vec3& x, double z_shift, WallContact& c) const {
    switch (shape.index()) {
      case 0:
        c = std::get<Plane>(shape).contact(x, z_shift);
        return true;
      case 1:
        return std::get<Cylinder>(shape).contact(x, z_shift, c);
      case 2:
        return std::get<Cone>(shape).contact(x, z_shift, c);
      default:
        return std::get<Disk>(shape).contact(x, z_shift, c);
    }
  }
};

}  // namespace vibro::geometry
