#pragma once
// The 3-vector used everywhere (SI units unless a name says otherwise).
#include <Eigen/Core>

namespace vibro::inline core {
using Vec3 = Eigen::Vector3d;
}  // namespace vibro::core
