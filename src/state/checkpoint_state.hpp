#pragma once
// Everything a Simulation needs to continue a run bit for bit: the grains (with the forces of
// the last step, which the next half kick uses), the neighbour and wall lists with their
// contact histories, the list-rebuild reference, the energy ledger and its previous-step parts,
// and each body's own state.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "state/energy_ledger.hpp"

namespace vibro::inline state {

struct CheckpointState {
  std::int64_t step = 0;
  std::vector<std::int64_t> id;
  std::vector<Vec3> x, v, omega, f, torque;
  std::vector<int> pair_offsets, pair_partners;
  std::vector<Vec3> pair_shears;
  std::int64_t pair_builds = 0;
  std::vector<int> wall_offsets, wall_indices;
  std::vector<Vec3> wall_shears;
  std::vector<Vec3> x_at_build;
  double shift_at_build = 0.0;
  std::vector<Vec3> f_pair, t_pair, f_wall, t_wall;
  double wall_power = 0.0;
  int pair_contacts = 0, wall_contacts = 0;
  EnergyLedger ledger;
  std::vector<std::vector<double>> bodies;  // RigidBody::save_state() of each body
};

}  // namespace vibro::state
