#include "bodies/rigid_body.hpp"

#include "core/errors.hpp"

namespace vibro {

std::vector<double> RigidBody::save_state() const {
  throw RuntimeFailure("body " + name() + " does not support checkpoints");
}

void RigidBody::load_state(const std::vector<double>&) {
  throw RuntimeFailure("body " + name() + " does not support checkpoints");
}

}  // namespace vibro
