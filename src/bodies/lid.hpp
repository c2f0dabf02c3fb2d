#pragma once
// What the rheometer reads from its lid, whichever model carries it: glued spheres
// (VerticalSlider) or a flat plate (PlateLid). Both are rigid bodies with one degree of
// freedom, the height z, under their own weight M g_z and the grains' reaction.
#include "bodies/rigid_body.hpp"

namespace vibro::inline bodies {

class Lid : public RigidBody {
 public:
  // The lid's coordinate [m]: the members' centre plane (spheres) or the underside (plate).
  virtual double z() const = 0;
  virtual double vz() const = 0;  // [m/s]
  // z force of the grains (and walls) on the lid at the last force evaluation [N].
  virtual double contact_force_z() const = 0;
  virtual double weight_z() const = 0;  // M g_z [N]
  virtual void set_state(double z_m, double vz_m_s) = 0;
  virtual void set_locked(bool locked) = 0;  // held at rest while locked
};

}  // namespace vibro::bodies
