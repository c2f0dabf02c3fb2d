#include "bodies/rigid_body.hpp"

#include <algorithm>

#include "core/errors.hpp"

namespace vibro::inline bodies {

double RigidBody::max_member_speed_sq(const ParticleState& p) const {
  double m = 0.0;
  for (int i : members()) m = std::max(m, p.v[i].squaredNorm());
  return m;
}

std::vector<double> RigidBody::save_state() const {
  throw RuntimeFailure("body " + name() + " does not support checkpoints");
}

void RigidBody::load_state(const std::vector<double>&) {
  throw RuntimeFailure("body " + name() + " does not support checkpoints");
}

}  // namespace vibro::bodies
