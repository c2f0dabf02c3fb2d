#pragma once
// The flat-plate lid (scene.lid.model: plate): a rigid horizontal disk of mass M, free to move
// along z only, whose underside is an analytic plane facing down (normal -z). It has no member
// spheres: the engine sees it as a carried wall (bodies/rigid_body.hpp) at height z, moving at
// vz, with LAMMPS wall/gran semantics (Hertz-Mindlin with per-grain tangential history,
// R* = r, m* = the grain's mass, as for the container walls).
//   F_z = (z force of the grains on the plate) + M g_z,
//   Velocity Verlet as the sphere lid (bodies/vertical_slider.hpp): vz += dt/2 F_z / M;
//   z += dt vz; forces at the new z with the half-kicked vz; vz += dt/2 F_z / M.
// It neither turns nor moves sideways, so the tangential part of the reaction does no work on it
// and is dropped (on the grains' side it is booked as a wall contact's work).
// The plane is unbounded: inside the container cylinder, whose radius is the lid's, it equals
// the disk of radius R.
#include <string>
#include <vector>

#include "bodies/lid.hpp"

namespace vibro::inline bodies {

class PlateLid : public Lid {
 public:
  // `z_m`: height of the underside; `friction`: false gives a plate with normal forces only.
  PlateLid(double z_m, double mass_kg, double gravity_z_m_s2, bool friction = true);

  const std::vector<int>& members() const override { return members_; }
  double body_mass() const override { return mass_; }
  std::string name() const override { return "lid"; }
  void initial_integrate(ParticleState& p, double dt, double t_s) override;
  void final_integrate(ParticleState& p, double dt, double t_s) override;
  void place_members(ParticleState&, double) const override {}
  void setup_forces(const ParticleState&, double) override {}  // the reaction is handed over
  double kinetic_energy() const override { return 0.5 * mass_ * vz_ * vz_; }
  double external_power() const override { return mass_ * gz_ * vz_; }
  double generalized_velocity() const override { return vz_; }
  double contact_load() const override { return fz_contacts_; }
  std::vector<double> save_state() const override {
    return {z_, vz_, fz_contacts_, locked_ ? 1.0 : 0.0, z_at_build_};
  }
  void load_state(const std::vector<double>& s) override;

  const Wall* carried_wall() const override { return &wall_; }
  double wall_shift_z() const override { return z_; }
  double wall_velocity_z() const override { return vz_; }
  void set_wall_reaction_z(double fz_n) override { fz_contacts_ = fz_n; }
  double wall_shift_at_build() const override { return z_at_build_; }
  void set_wall_shift_at_build(double z_m) override { z_at_build_ = z_m; }
  double gravitational_energy() const override { return -mass_ * gz_ * z_; }

  double z() const override { return z_; }
  double vz() const override { return vz_; }
  double contact_force_z() const override { return fz_contacts_; }
  double weight_z() const override { return mass_ * gz_; }
  void set_state(double z_m, double vz_m_s) override {
    z_ = z_m;
    vz_ = vz_m_s;
  }
  void set_locked(bool locked) override;

 private:
  void kick(double dt);

  std::vector<int> members_;  // none
  Wall wall_;
  double z_;
  double mass_;
  double gz_;
  double vz_ = 0.0;
  double fz_contacts_ = 0.0;
  double z_at_build_ = 0.0;
  bool locked_ = false;
};

}  // namespace vibro::bodies
