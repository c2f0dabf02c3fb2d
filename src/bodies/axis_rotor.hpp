#pragma once
// The vane: a rigid clump of spheres that turns about a fixed vertical axis through `pivot`
// (lab frame, 1 DOF: the angle theta and the angular velocity Omega about +z).
//   I = sum_members m (d_perp^2 + 0.4 r^2),   d_perp = member offset from the axis,
//   tau_z = sum_members [(d x F)_z + tau_z(member)] + T_ext,
//   Velocity Verlet: Omega += dt/2 tau_z / I; theta += dt Omega; members placed;
//                    forces; Omega += dt/2 tau_z / I; members' v = Omega z x d, omega = Omega z.
// While `locked` the vane is held at rest (pouring, compaction), whatever the torque.
#include <string>
#include <vector>

#include "bodies/rigid_body.hpp"

namespace vibro::inline bodies {

class AxisRotor : public RigidBody {
 public:
  // `offsets_m`: member centres relative to `pivot` at theta = 0. Every member has mass
  // `member_mass_kg` and radius `member_radius_m`.
  AxisRotor(std::vector<int> members, std::vector<Vec3> offsets_m, const Vec3& pivot_m,
            double member_mass_kg, double member_radius_m, double external_torque_n_m);

  // Offsets of a flat blade: n_long spheres along x, n_high along z, centre spacing
  // `spacing_m`, centred on the origin.
  static std::vector<Vec3> blade_offsets(int n_long, int n_high, double spacing_m);

  const std::vector<int>& members() const override { return members_; }
  double body_mass() const override { return mass_; }
  std::string name() const override { return "vane"; }
  void initial_integrate(ParticleState& p, double dt, double t_s) override;
  void final_integrate(ParticleState& p, double dt, double t_s) override;
  void place_members(ParticleState& p, double t_s) const override;
  void setup_forces(const ParticleState& p, double t_s) override;
  double kinetic_energy() const override { return 0.5 * inertia_ * omega_ * omega_; }
  double external_power() const override { return locked_ ? 0.0 : torque_ext_ * omega_; }
  double generalized_velocity() const override { return omega_; }
  double contact_load() const override { return torque_contacts_; }
  std::vector<double> save_state() const override {
    return {theta_, omega_, torque_contacts_, torque_ext_, locked_ ? 1.0 : 0.0};
  }
  void load_state(const std::vector<double>& s) override;

  double moment_of_inertia() const { return inertia_; }   // [kg m^2]
  double angle() const { return theta_; }                 // [rad]
  double angular_velocity() const { return omega_; }      // Omega [rad/s]
  double external_torque() const { return torque_ext_; }  // [N m]
  // z torque of the grains (and walls) on the members at the last force evaluation [N m].
  double contact_torque() const { return torque_contacts_; }
  const std::vector<Vec3>& offsets() const { return offsets_; }
  const Vec3& pivot() const { return pivot_; }
  double top_z() const;  // highest point of the blade [m]

  void set_external_torque(double t_n_m) { torque_ext_ = t_n_m; }
  void set_locked(bool locked);
  void set_state(double theta_rad, double omega_rad_s) {
    theta_ = theta_rad;
    omega_ = omega_rad_s;
  }

 private:
  double contact_torque_z(const ParticleState& p) const;
  void set_member_velocities(ParticleState& p) const;

  std::vector<int> members_;
  std::vector<Vec3> offsets_;
  Vec3 pivot_;
  double member_radius_;
  double mass_ = 0.0;
  double inertia_ = 0.0;
  double torque_ext_;
  double theta_ = 0.0, omega_ = 0.0;
  double torque_contacts_ = 0.0;
  bool locked_ = false;
};

}  // namespace vibro::bodies
