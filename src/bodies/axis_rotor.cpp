#include "bodies/axis_rotor.hpp"

#include <cmath>
#include <utility>

#include "core/errors.hpp"

namespace vibro::inline bodies {

AxisRotor::AxisRotor(std::vector<int> members, std::vector<Vec3> offsets_m, const Vec3& pivot_m,
                     double member_mass_kg, double member_radius_m, double external_torque_n_m)
    : members_(std::move(members)),
      offsets_(std::move(offsets_m)),
      pivot_(pivot_m),
      member_radius_(member_radius_m),
      torque_ext_(external_torque_n_m) {
  if (members_.size() != offsets_.size() || members_.empty()) {
    throw InputError("vane: needs one offset per member and at least one member");
  }
  for (const Vec3& d : offsets_) {
    mass_ += member_mass_kg;
    const double d_perp_sq = d.x() * d.x() + d.y() * d.y();
    inertia_ +=
        member_mass_kg * (d_perp_sq + kSphereInertiaFactor * member_radius_m * member_radius_m);
  }
}

std::vector<Vec3> AxisRotor::blade_offsets(int n_long, int n_high, double spacing_m) {
  std::vector<Vec3> out;
  for (int k = 0; k < n_high; ++k) {
    for (int i = 0; i < n_long; ++i) {
      out.emplace_back((i - 0.5 * (n_long - 1)) * spacing_m, 0.0,
                       (k - 0.5 * (n_high - 1)) * spacing_m);
    }
  }
  return out;
}

double AxisRotor::top_z() const {
  double top = -1e300;
  for (const Vec3& d : offsets_) top = std::max(top, pivot_.z() + d.z() + member_radius_);
  return top;
}

void AxisRotor::set_locked(bool locked) {
  locked_ = locked;
  if (locked_) omega_ = 0.0;
}

double AxisRotor::contact_torque_z(const ParticleState& p) const {
  // Lever arm from the axis; only its horizontal part enters (d x F)_z.
  double tau = 0.0;
  for (int i : members_) {
    const double dx = p.x[i].x() - pivot_.x(), dy = p.x[i].y() - pivot_.y();
    tau += dx * p.f[i].y() - dy * p.f[i].x() + p.torque[i].z();
  }
  return tau;
}

void AxisRotor::set_member_velocities(ParticleState& p) const {
  for (int i : members_) {
    const double dx = p.x[i].x() - pivot_.x(), dy = p.x[i].y() - pivot_.y();
    p.v[i] = Vec3(-omega_ * dy, omega_ * dx, 0.0);  // Omega z x d
    p.omega[i] = Vec3(0.0, 0.0, omega_);
  }
}

void AxisRotor::place_members(ParticleState& p, double /*t_s*/) const {
  const double c = std::cos(theta_), s = std::sin(theta_);
  for (std::size_t k = 0; k < members_.size(); ++k) {
    const Vec3& d = offsets_[k];
    p.x[members_[k]] = pivot_ + Vec3(c * d.x() - s * d.y(), s * d.x() + c * d.y(), d.z());
  }
  set_member_velocities(p);
}

void AxisRotor::setup_forces(const ParticleState& p, double /*t_s*/) {
  torque_contacts_ = contact_torque_z(p);
}

void AxisRotor::initial_integrate(ParticleState& p, double dt, double t_s) {
  if (!locked_) {
    omega_ += 0.5 * dt * (torque_contacts_ + torque_ext_) / inertia_;
    theta_ += dt * omega_;
  }
  place_members(p, t_s);
}

void AxisRotor::final_integrate(ParticleState& p, double dt, double /*t_s*/) {
  torque_contacts_ = contact_torque_z(p);
  if (!locked_) omega_ += 0.5 * dt * (torque_contacts_ + torque_ext_) / inertia_;
  set_member_velocities(p);
}

void AxisRotor::load_state(const std::vector<double>& s) {
  if (s.size() != 5) {
    throw InputError("checkpoint: body " + name() + " state has " + std::to_string(s.size()) +
                     " values, expected 5");
  }
  theta_ = s[0];
  omega_ = s[1];
  torque_contacts_ = s[2];
  torque_ext_ = s[3];
  locked_ = s[4] != 0.0;
}

}  // namespace vibro::bodies
