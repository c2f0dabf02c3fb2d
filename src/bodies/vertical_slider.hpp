#pragma once
// The lid: a rigid clump of spheres free to move along z only (1 DOF: height z of the members'
// plane and its velocity vz). Its mass M is its own (set from the pressure p = M g / (pi R^2)),
// not the members' sum.
//   F_z = sum_members f_z + M g_z,
//   Velocity Verlet: vz += dt/2 F_z / M; z += dt vz; members placed at (x_k, y_k, z);
//                    forces; vz += dt/2 F_z / M; members' v = (0, 0, vz), omega = 0.
// While `locked` the lid is held at rest.
#include <string>
#include <vector>

#include "bodies/lid.hpp"

namespace vibro::inline bodies {

struct LidLattice {
  std::vector<Vec3> offsets_m;  // (x, y, 0) of each member
  double spacing_m = 0.0;
  bool centred = true;  // a node on the axis, or the lattice shifted by half a spacing
};

class VerticalSlider : public Lid {
 public:
  VerticalSlider(std::vector<int> members, std::vector<Vec3> offsets_m, double z_m, double mass_kg,
                 double gravity_z_m_s2);

  // Square lattice of all nodes within `max_radius_m` of the axis, centred on it or shifted by
  // half a spacing, with the spacing and centring chosen so that the count is as close as
  // possible to `target_count` (centred first, then the smallest spacing, if several tie).
  static LidLattice square_lattice(double max_radius_m, int target_count);
  static int lattice_count(double max_radius_m, double spacing_m, bool centred);

  const std::vector<int>& members() const override { return members_; }
  double body_mass() const override { return mass_; }
  std::string name() const override { return "lid"; }
  void initial_integrate(ParticleState& p, double dt, double t_s) override;
  void final_integrate(ParticleState& p, double dt, double t_s) override;
  void place_members(ParticleState& p, double t_s) const override;
  // Every member moves at (0, 0, vz).
  double max_member_speed_sq(const ParticleState&) const override { return vz_ * vz_; }
  // As place_members() and initial_integrate() write them: (x, y) of the offset, z + its z,
  // velocity (0, 0, vz), no spin.
  bool member_state(std::size_t k, Vec3& x, Vec3& v, Vec3& w) const override {
    x = Vec3(offsets_[k].x(), offsets_[k].y(), z_ + offsets_[k].z());
    v = Vec3(0.0, 0.0, vz_);
    w.setZero();
    return true;
  }
  void setup_forces(const ParticleState& p, double t_s) override;
  double kinetic_energy() const override { return 0.5 * mass_ * vz_ * vz_; }
  double external_power() const override { return mass_ * gz_ * vz_; }
  double generalized_velocity() const override { return vz_; }
  double contact_load() const override { return fz_contacts_; }
  std::vector<double> save_state() const override {
    return {z_, vz_, fz_contacts_, locked_ ? 1.0 : 0.0};
  }
  void load_state(const std::vector<double>& s) override;

  double z() const override { return z_; }    // [m]
  double vz() const override { return vz_; }  // [m/s]
  // z force of the grains and walls on the members at the last force evaluation [N].
  double contact_force_z() const override { return fz_contacts_; }
  double weight_z() const override { return mass_ * gz_; }  // M g_z [N]
  void set_state(double z_m, double vz_m_s) override {
    z_ = z_m;
    vz_ = vz_m_s;
  }
  void set_locked(bool locked) override;

 private:
  double members_force_z(const ParticleState& p) const;

  std::vector<int> members_;
  std::vector<Vec3> offsets_;
  double z_;
  double mass_;
  double gz_;
  double vz_ = 0.0;
  double fz_contacts_ = 0.0;
  bool locked_ = false;
};

}  // namespace vibro::bodies
