#pragma once
// The grains' state as structure-of-arrays (one array per quantity, SI units), as LAMMPS keeps it.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace vibro::inline state {

struct ParticleState {
  std::vector<std::int64_t> id;  // external ids (1-based, stable across runs)
  std::vector<Vec3> x;           // position [m]
  std::vector<Vec3> v;           // velocity [m/s]
  std::vector<Vec3> omega;       // angular velocity [rad/s]
  std::vector<Vec3> f;           // total force [N]
  std::vector<Vec3> torque;      // total torque [N m]
  std::vector<double> radius;    // [m]
  std::vector<double> mass;      // [kg]

  std::size_t size() const { return x.size(); }

  void add(std::int64_t id_, const Vec3& x_, const Vec3& v_, const Vec3& omega_, double radius_,
           double mass_) {
    id.push_back(id_);
    x.push_back(x_);
    v.push_back(v_);
    omega.push_back(omega_);
    f.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    radius.push_back(radius_);
    mass.push_back(mass_);
  }
};

// Moment of inertia factor of a solid sphere, I = 0.4 m r^2 (LAMMPS nve/sphere).
inline constexpr double kSphereInertiaFactor = 0.4;

}  // namespace vibro::state
