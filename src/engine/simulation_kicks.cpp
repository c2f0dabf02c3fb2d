// The velocity-Verlet kicks and drift of the free grains and the energy ledger's works per step.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "contact/hertz_history.hpp"
#include "contact/hertz_history_batch.hpp"
#include "core/errors.hpp"
#include "engine/detail/kick_kernels.hpp"
#include "engine/simulation.hpp"

namespace vibro::inline engine {

void Simulation::precompute_kicks() {
  // The factors of nve/sphere's half kick, computed as LAMMPS does each step (same rounding).
  const double dtf = 0.5 * dt_;
  const double dtfrotate = dtf / kSphereInertiaFactor;
  // Per component for the flat loops (each particle's factor three times); m g is the product
  // the per-particle form forms.
  kick_v3_.resize(3 * p_.size());
  kick_w3_.resize(3 * p_.size());
  gravity3_.resize(3 * p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) {
    // Body members move with their body, not by nve/sphere.
    const bool free = body_of_[i] < 0;
    const double kick_v = free ? dtf / p_.mass[i] : 0.0;
    const double kick_w = free ? dtfrotate / (p_.radius[i] * p_.radius[i] * p_.mass[i]) : 0.0;
    for (int d = 0; d < 3; ++d) {
      kick_v3_[3 * i + d] = kick_v;
      kick_w3_[3 * i + d] = kick_w;
      gravity3_[3 * i + d] = gravity_mass_[i] * gravity_[d];
    }
  }
  // The ledger's mask, where body members sit among the kicked particles.
  ledger_free3_.clear();
  if (kick_count_ + members_.size() != p_.size()) {
    ledger_free3_.resize(3 * p_.size());
    for (std::size_t c = 0; c < ledger_free3_.size(); ++c) {
      ledger_free3_[c] = body_of_[c / 3] < 0 ? 1.0 : 0.0;
    }
  }
  // The same m g for every kicked grain (compared bit for bit): the ledger's kick takes it as
  // three scalars instead of a stream.
  gravity_uniform_ = kick_count_ > 0 && kick_count_ + members_.size() == p_.size();
  for (std::size_t c = 3; c < 3 * kick_count_ && gravity_uniform_; ++c) {
    gravity_uniform_ = std::memcmp(&gravity3_[c], &gravity3_[c % 3], sizeof(double)) == 0;
  }
  // One grain kind (the rheometer's): the kicks use the two factors as scalars.
  kick_uniform_ = kick_count_ > 0;
  for (std::size_t c = 0; c < 3 * kick_count_; ++c) {
    kick_uniform_ = kick_uniform_ && kick_v3_[c] == kick_v3_[0] && kick_w3_[c] == kick_w3_[0];
  }
}

bool Simulation::kick_drift(std::size_t i_begin, std::size_t i_end, double& max_speed_sq) {
  // The ledger needs this step's first v and omega, but reconstructs them from f and torque
  // (ledger_kick_kernel.hpp) instead of a copy made here.
  const std::size_t c = 3 * i_begin, count = 3 * (i_end - i_begin);
  const unsigned bad = kick_drift_flat(count, p_.v.data()->data() + c, p_.omega.data()->data() + c,
                                       p_.f.data()->data() + c, p_.torque.data()->data() + c,
                                       kick_factors(c), p_.x.data()->data() + c, dt_);
  max_speed_sq = max_speed_sq_flat(i_end - i_begin, p_.v.data()->data() + c, max_speed_sq);
  return bad == 0;
}

bool Simulation::half_kick(std::size_t i_begin, std::size_t i_end) {
  const std::size_t c = 3 * i_begin;
  return half_kick_flat(3 * (i_end - i_begin), p_.v.data()->data() + c, p_.omega.data()->data() + c,
                        p_.f.data()->data() + c, p_.torque.data()->data() + c, kick_factors(c),
                        direct_forces() ? gravity3_.data() + c : nullptr) == 0;
}

bool Simulation::kick_ledger(std::size_t i_begin, std::size_t i_end, LedgerLanes& lanes) {
  if (!track_energy_) return half_kick(i_begin, i_end);
  // One pass: the force parts' sum, the kick and the ledger's products. Body members move with
  // their body (their products are masked out); their contact loads are booked through it.
  return ledger_kick_flat(3 * i_begin, 3 * i_end, ledger_kick_arrays(), kick_factors(0), &lanes,
                          nullptr) == 0;
}

void Simulation::begin_ledger_step() {
  if (!track_energy_) return;
  // The last step's parts become the previous ones; the force pass overwrites the others (the
  // pair parts' buffer already cleared over the free grains by the last ledger kick).
  std::swap(f_pair_prev_, f_pair_);
  std::swap(t_pair_prev_, t_pair_);
  std::swap(f_wall_prev_, f_wall_);
  std::swap(t_wall_prev_, t_wall_);
  std::swap(pair_clear_, pair_prev_clear_);
  wall_power_prev_ = wall_power_;
  save_body_ledger_state();
}

void Simulation::save_body_ledger_state() {
  body_prev_.resize(bodies_.size());
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    body_prev_[b] = {bodies_[b]->generalized_velocity(), bodies_[b]->contact_load(),
                     bodies_[b]->external_power()};
  }
}

void Simulation::add_ledger_works(const LedgerLanes& lanes) {
  double works[3];
  ledger_lane_totals(lanes, works);
  const double q = 0.25 * dt_;
  ledger_.work_pair += q * works[0];
  ledger_.work_wall_contact += q * works[1];
  ledger_.work_gravity += q * (2.0 * works[2]);
  ledger_.work_walls_injected += 0.5 * dt_ * (wall_power_prev_ + wall_power_);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const RigidBody& body = *bodies_[b];
    const BodyLedgerState& prev = body_prev_[b];
    ledger_.work_body_contacts +=
        q * (prev.load + body.contact_load()) * (prev.velocity + body.generalized_velocity());
    ledger_.work_body_external += 0.5 * dt_ * (prev.external_power + body.external_power());
  }
}

}  // namespace vibro::engine
