#pragma once
// A rigid clump of grains with constrained degrees of freedom (the vane: rotation about a fixed
// axis; the lid: translation along z). Its members are ordinary entries of the ParticleState, so
// contacts with them use the same pair and wall code; the engine
//   - uses body_mass() as the member's m in m* (as LAMMPS does for `fix rigid` bodies),
//   - skips pairs of members of the same body, applies no gravity and no nve/sphere update to
//     members,
//   - calls initial_integrate() after the grains' drift (the body sets its members' x, v, omega)
//     and final_integrate() after the forces (the body reads its members' f and torque, adds its
//     own external loads, and sets its members' v and omega).
// One virtual call per body per half step; nothing per contact.
// A body may instead carry an analytic wall (the plate lid, bodies/plate_lid.hpp): the engine
// then treats that wall like a container wall whose z shift and velocity are the body's, and
// hands the body the z sum of the reactions of its contacts.
#include <string>
#include <vector>

#include "geometry/wall.hpp"
#include "state/particle_state.hpp"

namespace vibro::inline bodies {

class RigidBody {
 public:
  virtual ~RigidBody() = default;
  virtual const std::vector<int>& members() const = 0;  // indices into the ParticleState
  virtual double body_mass() const = 0;                 // [kg]
  virtual std::string name() const = 0;
  // Half kick of the body's velocity from the last forces, drift of its coordinate, then the
  // members' x, v, omega from the new state. `t_s` is the time after the drift.
  virtual void initial_integrate(ParticleState& p, double dt, double t_s) = 0;
  // Second half kick from the members' current f and torque; sets members' v and omega.
  virtual void final_integrate(ParticleState& p, double dt, double t_s) = 0;
  // Sets the members' x, v, omega from the body's current state (at setup, before any force).
  virtual void place_members(ParticleState& p, double t_s) const = 0;
  // Reads the members' forces at setup (no kick) so that the first half kick has them.
  virtual void setup_forces(const ParticleState& p, double t_s) = 0;
  // The largest |v|^2 of the members as initial_integrate() left them [m^2/s^2], for the
  // engine's bound on displacements (a body whose members share one velocity says so without
  // visiting them).
  virtual double max_member_speed_sq(const ParticleState& p) const;
  // Member k's (index into members()) x, v, omega as initial_integrate() left them, formed from
  // the body's own state, bit for bit what the particle arrays hold; false if the body cannot
  // say without them. Threads read a partner member this way instead of from the arrays that
  // the main thread writes every step (bodies/vertical_slider.hpp).
  virtual bool member_state(std::size_t /*k*/, Vec3& /*x*/, Vec3& /*v*/, Vec3& /*w*/) const {
    return false;
  }
  // Kinetic energy of the body's constrained motion [J].
  virtual double kinetic_energy() const = 0;
  // Power of the body's own external loads (its weight, an applied torque) at the current
  // state [W], for the energy ledger: constant loads make the trapezoid dt/2 (P_old + P_new)
  // exact for velocity Verlet.
  virtual double external_power() const { return 0.0; }
  // The body's one degree of freedom for the ledger: its velocity (vz, or Omega) and the
  // generalised load of the contacts on its members (force z, or torque z) at the last force
  // evaluation; dt/4 (Q_old + Q_new)(u_old + u_new) is then exactly the change of kinetic
  // energy that the contacts cause in a velocity-Verlet step.
  virtual double generalized_velocity() const = 0;
  virtual double contact_load() const = 0;
  // The body's own state (coordinate, velocity, last loads) for checkpoints; a body that
  // does not override these cannot be checkpointed.
  virtual std::vector<double> save_state() const;
  virtual void load_state(const std::vector<double>& state);

  // The carried wall, or null (most bodies). Its shape is placed at z shift 0; the engine
  // translates it by wall_shift_z() and uses (0, 0, wall_velocity_z()) as the wall velocity
  // in its contacts, and calls set_wall_reaction_z() with the z force the grains exert on it
  // after each force evaluation (before setup_forces() and final_integrate()).
  virtual const Wall* carried_wall() const { return nullptr; }
  virtual double wall_shift_z() const { return 0.0; }     // [m]
  virtual double wall_velocity_z() const { return 0.0; }  // [m/s]
  virtual void set_wall_reaction_z(double /*fz_n*/) {}
  // The shift at the engine's last wall-list build. The body keeps it in its saved state so
  // that a restarted run makes the same list-rebuild decisions (bitwise restarts).
  virtual double wall_shift_at_build() const { return 0.0; }
  virtual void set_wall_shift_at_build(double /*z_m*/) {}
  // Gravitational energy of a body without members [J] (-M g . x of its centre); a body with
  // members has it in the members' masses, which the engine's per-particle sums see.
  virtual double gravitational_energy() const { return 0.0; }
};

}  // namespace vibro::bodies
