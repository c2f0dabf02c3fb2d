// The engine's state saved into and restored from a CheckpointState (bit for bit).
#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/hertz_history.hpp"
#include "contact/hertz_history_batch.hpp"
#include "core/errors.hpp"
#include "engine/detail/kick_kernels.hpp"
#include "engine/simulation.hpp"

namespace vibro::inline engine {

CheckpointState Simulation::save_checkpoint() const {
  CheckpointState c;
  c.step = step_;
  c.id = p_.id;
  c.x = p_.x;
  c.v = p_.v;
  c.omega = p_.omega;
  c.f = p_.f;
  c.torque = p_.torque;
  c.pair_offsets = pairs_.offsets();
  c.pair_partners = pairs_.partners();
  c.pair_shears = pruned_.merged_history(pairs_);
  c.pair_builds = pairs_.build_count();
  c.wall_offsets = wall_list_.offsets();
  c.wall_indices = wall_list_.walls();
  c.wall_shears = wall_list_.shears();
  c.x_at_build = x_at_build_;
  c.shift_at_build = shift_at_build_;
  c.f_pair = f_pair_;
  c.t_pair = t_pair_;
  c.f_wall = f_wall_;
  c.t_wall = t_wall_;
  c.wall_power = wall_power_;
  c.pair_contacts = pair_contacts_;
  c.wall_contacts = wall_contacts_;
  c.ledger = ledger_;
  for (const auto& b : bodies_) c.bodies.push_back(b->save_state());
  return c;
}

void Simulation::restore_checkpoint(const CheckpointState& c) {
  const std::size_t n = p_.size();
  auto check = [&](std::size_t got, std::size_t want, const char* what) {
    if (got != want) {
      throw InputError(std::string("checkpoint does not match this configuration: ") + what +
                       " has " + std::to_string(got) + " entries, expected " +
                       std::to_string(want));
    }
  };
  check(c.x.size(), n, "positions");
  check(c.bodies.size(), bodies_.size(), "bodies");
  check(c.pair_offsets.size(), n + 1, "pair list offsets");
  check(c.wall_offsets.size(), n + 1, "wall list offsets");
  for (std::size_t i = 0; i < n; ++i) {
    if (c.id[i] != p_.id[i]) {
      throw InputError("checkpoint does not match this configuration: grain " + std::to_string(i) +
                       " has id " + std::to_string(c.id[i]) + ", expected " +
                       std::to_string(p_.id[i]));
    }
  }
  if (!setup_done_) precompute_kicks();
  step_ = c.step;
  p_.x = c.x;
  p_.v = c.v;
  p_.omega = c.omega;
  p_.f = c.f;
  p_.torque = c.torque;
  pruned_.discard_history();
  pairs_.restore(c.pair_offsets, c.pair_partners, c.pair_shears, c.pair_builds);
  wall_list_.restore(c.wall_offsets, c.wall_indices, c.wall_shears);
  x_at_build_ = c.x_at_build;
  shift_at_build_ = c.shift_at_build;
  f_pair_ = c.f_pair;
  t_pair_ = c.t_pair;
  f_wall_ = c.f_wall;
  t_wall_ = c.t_wall;
  wall_power_ = c.wall_power;
  pair_contacts_ = c.pair_contacts;
  wall_contacts_ = c.wall_contacts;
  ledger_ = c.ledger;
  for (std::size_t b = 0; b < bodies_.size(); ++b) bodies_[b]->load_state(c.bodies[b]);
  // The pruned list and the swapped-out force buffers are derived state, rebuilt or cleared
  // here: pruning at the last force pass's positions is exact, so this changes no bit.
  prune_pairs();
  moved_since_build_ = std::numeric_limits<double>::infinity();  // unknown: test exactly
  wall_zero_pending_ = 2;
  pair_clear_ = pair_prev_clear_ = false;
  for (auto* a : {&f_pair_prev_, &t_pair_prev_, &f_wall_prev_, &t_wall_prev_}) {
    a->assign(n, Vec3::Zero());
  }
  setup_done_ = true;  // no new setup: that would recompute forces without history update
}

}  // namespace vibro::engine
