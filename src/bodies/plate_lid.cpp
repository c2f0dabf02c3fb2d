#include "bodies/plate_lid.hpp"

#include <string>

#include "core/errors.hpp"

namespace vibro::inline bodies {

PlateLid::PlateLid(double z_m, double mass_kg, double gravity_z_m_s2, bool friction)
    : z_(z_m), mass_(mass_kg), gz_(gravity_z_m_s2), z_at_build_(z_m) {
  if (!(mass_ > 0.0)) throw InputError("lid (plate): mass must be positive");
  // The underside at z shift 0; the engine translates it by z_.
  wall_.shape = Plane{Vec3(0.0, 0.0, 0.0), Vec3(0.0, 0.0, -1.0)};
  wall_.moving = false;  // not driven: its motion is the body's own
  wall_.tangential = friction;
  wall_.name = "lid (plate)";
}

void PlateLid::set_locked(bool locked) {
  locked_ = locked;
  if (locked_) vz_ = 0.0;
}

void PlateLid::kick(double dt) {
  // Same expression as the sphere lid's, so both integrate identically for the same loads.
  if (!locked_) vz_ += 0.5 * dt * (fz_contacts_ + mass_ * gz_) / mass_;
}

void PlateLid::initial_integrate(ParticleState&, double dt, double) {
  kick(dt);
  if (!locked_) z_ += dt * vz_;
}

void PlateLid::final_integrate(ParticleState&, double dt, double) { kick(dt); }

void PlateLid::load_state(const std::vector<double>& s) {
  if (s.size() != 5) {
    throw InputError("checkpoint: body " + name() + " (plate) state has " +
                     std::to_string(s.size()) + " values, expected 5");
  }
  z_ = s[0];
  vz_ = s[1];
  fz_contacts_ = s[2];
  locked_ = s[3] != 0.0;
  z_at_build_ = s[4];
}

}  // namespace vibro::bodies
