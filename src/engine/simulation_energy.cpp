// Energies of the current state: kinetic (grains and bodies), gravitational and elastic.
#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/hertz_history.hpp"
#include "contact/hertz_history_batch.hpp"
#include "core/errors.hpp"
#include "engine/detail/kick_kernels.hpp"
#include "engine/simulation.hpp"

namespace vibro::inline engine {

double Simulation::kinetic_energy_translational() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) e += 0.5 * p_.mass[i] * p_.v[i].squaredNorm();
  // A body without members (the plate lid) is invisible to the per-particle sum.
  for (const auto& b : bodies_) {
    if (b->members().empty()) e += b->kinetic_energy();
  }
  return e;
}

double Simulation::kinetic_energy_rotational() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    e += 0.5 * kSphereInertiaFactor * p_.mass[i] * p_.radius[i] * p_.radius[i] *
         p_.omega[i].squaredNorm();
  }
  return e;
}

double Simulation::gravitational_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) e -= p_.mass[i] * gravity_.dot(p_.x[i]);
  for (const auto& b : bodies_) {
    if (b->members().empty()) e += b->gravitational_energy();
  }
  return e;
}

double Simulation::elastic_energy() const {
  // Normal: U = 2/5 kn sqrt(R*) d^(5/2) = 0.4 kn a d^2; tangential spring: 1/2 kt a |s|^2.
  double e = 0.0;
  auto add = [&](double d, double reff, const Vec3& s) {
    const double a = std::sqrt(d * reff);
    e += 0.4 * mat_.kn * a * d * d + 0.5 * mat_.kt * a * s.squaredNorm();
  };
  // The pruned entries hold every touching pair of the last force pass, in list order.
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (int m = pruned_.begin(i); m < pruned_.end(i); ++m) {
      const int j = pruned_.partner(m);
      const double radsum = p_.radius[i] + p_.radius[j];
      const double r = (p_.x[i] - p_.x[j]).norm();
      if (r < radsum) {
        add(radsum - r, p_.radius[i] * p_.radius[j] / radsum, pruned_.shear(m));
      }
    }
  }
  std::vector<double> offset(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) offset[w] = wall_offset(w);
  const WallList& wl = wall_list_;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (int k = wl.begin(i); k < wl.end(i); ++k) {
      const Wall& w = walls_[wl.wall(k)];
      WallContact wc;
      if (!w.contact(p_.x[i], offset[wl.wall(k)], wc)) continue;
      const double ri = p_.radius[i];
      if (wc.rsq > ri * ri) continue;
      add(ri - std::sqrt(wc.rsq), wall_reduced_radius(ri, wc.curvature_radius), wl.shear(k));
    }
  }
  return e;
}

double Simulation::wall_power_on_grains() const {
  // Only grains of the wall list can touch a wall; each one's wall force is the current one
  // (set to zero or summed afresh every force pass), so the sum runs over the list, in index
  // order: the same value for any thread count.
  double power = 0.0;
  for (const int g : wall_list_.grains()) {
    const std::size_t i = static_cast<std::size_t>(g);
    if (body_of_[i] >= 0) continue;  // a body's members pass their loads to the body
    power += f_wall_[i].dot(p_.v[i]);
  }
  return power;
}

}  // namespace vibro::engine
