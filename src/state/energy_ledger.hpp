#pragma once
// Cumulative energy bookkeeping [J]. The works are accumulated with the exact discrete identity
// of velocity Verlet: with v^{n+1} = v^n + dt/(2m) (F^n + F^{n+1}),
//   m/2 (|v^{n+1}|^2 - |v^n|^2) = dt/4 (F^n + F^{n+1}) . (v^n + v^{n+1}),
// and the same for rotation with the torque and 0.4 m r^2. Splitting F into gravity, grain-grain
// contacts and wall contacts gives works whose sum equals the change of kinetic energy to
// round-off; that is the ledger's closure test. The physical split follows from it:
//   work injected by the moving walls  W_in = int sum F_wall . v_wall dt (trapezoid),
//   elastic energy U_el (Hertz normal 2/5 kn sqrt(R*) d^(5/2) plus tangential 1/2 kt a |s|^2),
//   dissipated D = W_in - (W_pair + W_wall_contact) ... see dissipated() below.

namespace vibro::inline state {

struct EnergyLedger {
  double work_gravity = 0.0;         // work of gravity on the grains
  double work_pair = 0.0;            // work of grain-grain contact forces and torques
  double work_wall_contact = 0.0;    // work of wall contact forces and torques on the grains
  double work_walls_injected = 0.0;  // work done by the moving walls (F . v_wall)
  double work_body_contacts = 0.0;   // work of the contact loads on rigid bodies (lid, vane)
  double work_body_external = 0.0;   // work of the bodies' own loads (lid weight, vane torque)
  double kinetic_initial = 0.0;      // kinetic energy at setup (translational + rotational)
  double elastic_initial = 0.0;      // elastic energy at setup

  // Change of kinetic energy the works account for (equal to the actual change to round-off).
  double kinetic_change_from_works() const {
    return work_gravity + work_pair + work_wall_contact + work_body_contacts + work_body_external;
  }

  // Energy lost in the contacts: the contact forces' total work is what the walls injected
  // minus what the contacts stored (elastic) and dissipated.
  double dissipated(double elastic_now) const {
    return work_walls_injected - (work_pair + work_wall_contact + work_body_contacts) -
           (elastic_now - elastic_initial);
  }
};

}  // namespace vibro::state
