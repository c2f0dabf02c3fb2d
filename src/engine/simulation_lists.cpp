// Neighbour-list upkeep: when to rebuild, the rebuild, the pruned pair list and the walls'
// offsets.
#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/hertz_history.hpp"
#include "contact/hertz_history_batch.hpp"
#include "core/errors.hpp"
#include "engine/detail/kick_kernels.hpp"
#include "engine/simulation.hpp"

namespace vibro::inline engine {

void Simulation::build_lists() {
  pruned_.release_history(pairs_);  // the build carries the history over
  pairs_.build(p_.x, p_.radius, skin_, bodies_.empty() ? nullptr : &body_of_);
  shift_at_build_ = wall_shift();
  update_wall_offsets();
  wall_list_.build(p_.x, p_.radius, walls_, wall_shift_now_, skin_);
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (wall_body_[w] >= 0) bodies_[wall_body_[w]]->set_wall_shift_at_build(wall_shift_now_[w]);
  }
  x_at_build_ = p_.x;
  moved_since_build_ = 0.0;
  exact_test_due_ = false;
  // Grains may have left the wall list: the next two passes (this one and the one whose
  // swapped-in buffer still holds the old list's values) clear the wall-force arrays.
  wall_zero_pending_ = 2;
  prune_pairs();
}

void Simulation::prune_pairs() {
  pruned_.prune(pairs_, p_.x, p_.radius, contact_mass_, prune_margin_);
  moved_since_prune_ = 0.0;
  pruned_valid_ = true;
  if (threads_ > 1) set_range_cuts();
}

void Simulation::update_wall_offsets() {
  const double shift = wall_shift();
  const double vz = wall_velocity();
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (wall_body_[w] >= 0) {
      const RigidBody& b = *bodies_[wall_body_[w]];
      wall_shift_now_[w] = b.wall_shift_z();
      wall_vz_now_[w] = b.wall_velocity_z();
    } else {
      wall_shift_now_[w] = walls_[w].moving ? shift : 0.0;
      wall_vz_now_[w] = walls_[w].moving ? vz : 0.0;
    }
  }
}

void Simulation::update_lists(double max_speed_sq, double kicked_disp_sq) {
  // This step moved every particle by at most dt |v|max (members: their body's velocity at
  // the member, set by initial_integrate); the sum of these bounds since a build or pruning
  // bounds the displacement since then (with slack for the rounding of x += dt v).
  for (const auto& b : bodies_) max_speed_sq = std::max(max_speed_sq, b->max_member_speed_sq(p_));
  const double step_bound = dt_ * std::sqrt(max_speed_sq) * (1.0 + 1e-9) + 1e-15;
  if (!(step_bound <= 1e300)) check_finite();
  moved_since_build_ += step_bound;
  moved_since_prune_ += step_bound;
  // The exact LAMMPS-style test only when the bound cannot rule a rebuild out: the same
  // decisions as testing every step.
  bool rebuild = false;
  if (moved_since_build_ + wall_displacement() > 0.5 * skin_) {
    // A maximum: the same value whichever threads formed its parts.
    const double max_sq = kicked_disp_sq >= 0.0
                              ? max_displacement_sq(kick_count_, p_.size(), kicked_disp_sq)
                              : max_displacement_sq(0, p_.size(), 0.0);
    rebuild = needs_rebuild(max_sq);
    exact_test_due_ = !rebuild;
  }
  if (rebuild) {
    build_lists();
  } else if (!pruned_valid_ || moved_since_prune_ > 0.5 * prune_margin_) {
    prune_pairs();
  }
}

}  // namespace vibro::engine
