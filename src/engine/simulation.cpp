#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "contact/hertz_history.hpp"
#include "contact/hertz_history_batch.hpp"
#include "core/errors.hpp"
#include "engine/detail/kick_kernels.hpp"

namespace vibro {

namespace {

std::string where(std::int64_t step, double t) {
  std::ostringstream s;
  s << "at step " << step << " (t = " << t << " s)";
  return s.str();
}

}  // namespace

double prune_margin_for(double dt_s) { return std::max(5e-5, 5.0 * dt_s); }

Simulation::Simulation(SimulationSetup s)
    : p_(std::move(s.particles)),
      walls_(std::move(s.walls)),
      mat_(s.material),
      drive_(s.drive),
      gravity_(s.gravity),
      dt_(s.dt_s),
      skin_(s.skin_m),
      prune_margin_(std::min(s.prune_margin_m > 0.0 ? s.prune_margin_m : prune_margin_for(s.dt_s),
                             s.skin_m)),
      track_energy_(s.track_energy),
      max_overlap_ratio_(s.max_overlap_ratio),
      block_(std::make_unique<ContactBlock>()) {
  mat_normal_only_ = mat_;
  mat_normal_only_.mu = 0.0;
  mat_normal_only_.tangential_damping = false;
  const std::size_t n = p_.size();
  bodies_ = std::move(s.bodies);
  body_of_.assign(n, -1);
  contact_mass_ = p_.mass;
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    for (int i : bodies_[b]->members()) {
      if (i < 0 || static_cast<std::size_t>(i) >= n || body_of_[i] != -1) {
        throw InputError("body " + bodies_[b]->name() + ": member index " + std::to_string(i) +
                         " is out of range or already in another body");
      }
      body_of_[i] = static_cast<int>(b);
      contact_mass_[i] = bodies_[b]->body_mass();
    }
  }
  member_slot_.assign(n, -1);
  body_gives_member_state_.assign(bodies_.size(), 0);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const std::vector<int>& members = bodies_[b]->members();
    for (std::size_t k = 0; k < members.size(); ++k) member_slot_[members[k]] = static_cast<int>(k);
    Vec3 x, v, w;
    body_gives_member_state_[b] = !members.empty() && bodies_[b]->member_state(0, x, v, w);
  }
  gravity_mass_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    gravity_mass_[i] = body_of_[i] < 0 ? p_.mass[i] : 0.0;
    if (body_of_[i] >= 0) members_.push_back(static_cast<int>(i));
  }
  // Scenes put the members after the free grains; then the per-grain passes stop there.
  // Otherwise they visit everything (members have zero kick factors and are skipped by the
  // ledger), which gives the same free-grain results.
  kick_count_ = members_.empty() ? n : static_cast<std::size_t>(members_.front());
  if (members_.size() != n - kick_count_) kick_count_ = n;
  wall_body_.assign(walls_.size(), -1);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    if (const Wall* w = bodies_[b]->carried_wall()) {
      walls_.push_back(*w);
      wall_body_.push_back(static_cast<int>(b));
    }
  }
  wall_shift_now_.assign(walls_.size(), 0.0);
  wall_vz_now_.assign(walls_.size(), 0.0);
  wall_reaction_.assign(walls_.size(), 0.0);
  parts_.assign(1, ThreadPart{});
  for (auto* a : {&f_pair_, &t_pair_, &f_wall_, &t_wall_, &v_prev_, &w_prev_, &f_pair_prev_,
                  &t_pair_prev_, &f_wall_prev_, &t_wall_prev_}) {
    a->assign(n, Vec3::Zero());
  }
}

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

double Simulation::wall_offset(std::size_t w) const {
  if (wall_body_[w] >= 0) return bodies_[wall_body_[w]]->wall_shift_z();
  return walls_[w].moving ? wall_shift() : 0.0;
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

bool Simulation::needs_rebuild(double max_sq) const {
  // LAMMPS `check yes`: rebuild when any grain moved more than half the skin. A grain-wall gap
  // also changes by the walls' own displacement, so that counts against the same margin.
  const double half = 0.5 * skin_;
  return max_sq > half * half || std::sqrt(max_sq) + wall_displacement() > half;
}

void Simulation::setup() {
  precompute_kicks();
  for (const auto& b : bodies_) b->place_members(p_, time());
  build_lists();
  compute_forces(/*update_history=*/false);
  if (direct_forces()) add_gravity(0, p_.size());
  for (const auto& b : bodies_) b->setup_forces(p_, time());
  check_finite();
  ledger_ = EnergyLedger{};
  ledger_.kinetic_initial = kinetic_energy_translational() + kinetic_energy_rotational();
  ledger_.elastic_initial = elastic_energy();
  wall_power_prev_ = wall_power_;
  setup_done_ = true;
}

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
  // One grain kind (the rheometer's): the kicks use the two factors as scalars.
  kick_uniform_ = kick_count_ > 0;
  for (std::size_t c = 0; c < 3 * kick_count_; ++c) {
    kick_uniform_ = kick_uniform_ && kick_v3_[c] == kick_v3_[0] && kick_w3_[c] == kick_w3_[0];
  }
}

KickFactors Simulation::kick_factors(std::size_t c) const {
  if (kick_uniform_) return KickFactors{nullptr, nullptr, kick_v3_[0], kick_w3_[0]};
  return KickFactors{kick_v3_.data() + c, kick_w3_.data() + c, 0.0, 0.0};
}

bool Simulation::kick_drift(std::size_t i_begin, std::size_t i_end, double& max_speed_sq) {
  const std::size_t c = 3 * i_begin, count = 3 * (i_end - i_begin);
  const bool save = track_energy_;
  const unsigned bad = kick_drift_flat(
      count, p_.v.data()->data() + c, p_.omega.data()->data() + c, p_.f.data()->data() + c,
      p_.torque.data()->data() + c, kick_factors(c), p_.x.data()->data() + c, dt_,
      save ? v_prev_.data()->data() + c : nullptr, save ? w_prev_.data()->data() + c : nullptr);
  max_speed_sq = max_speed_sq_flat(i_end - i_begin, p_.v.data()->data() + c, max_speed_sq);
  return bad == 0;
}

double Simulation::wall_displacement() const {
  double wall_disp = std::fabs(wall_shift() - shift_at_build_);
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (wall_body_[w] < 0) continue;
    const RigidBody& b = *bodies_[wall_body_[w]];
    wall_disp = std::max(wall_disp, std::fabs(b.wall_shift_z() - b.wall_shift_at_build()));
  }
  return wall_disp;
}

double Simulation::max_displacement_sq(std::size_t i_begin, std::size_t i_end,
                                       double max_sq) const {
  if (i_end <= i_begin) return max_sq;
  return max_displacement_sq_flat(i_end - i_begin, p_.x[i_begin].data(),
                                  x_at_build_[i_begin].data(), max_sq);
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
    const double max_sq =
        kicked_disp_sq >= 0.0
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

bool Simulation::half_kick(std::size_t i_begin, std::size_t i_end) {
  const std::size_t c = 3 * i_begin;
  return half_kick_flat(3 * (i_end - i_begin), p_.v.data()->data() + c, p_.omega.data()->data() + c,
                        p_.f.data()->data() + c, p_.torque.data()->data() + c, kick_factors(c),
                        direct_forces() ? gravity3_.data() + c : nullptr) == 0;
}

LedgerArrays Simulation::ledger_arrays() const {
  auto d = [](const std::vector<Vec3>& a) { return a.data()->data(); };
  return LedgerArrays{d(p_.v),
                      d(v_prev_),
                      d(p_.omega),
                      d(w_prev_),
                      d(f_pair_),
                      d(f_pair_prev_),
                      d(t_pair_),
                      d(t_pair_prev_),
                      d(f_wall_),
                      d(f_wall_prev_),
                      d(t_wall_),
                      d(t_wall_prev_),
                      p_.mass.data(),
                      members_.empty() ? nullptr : body_of_.data(),
                      {gravity_.x(), gravity_.y(), gravity_.z()}};
}

bool Simulation::kick_ledger(std::size_t i_begin, std::size_t i_end, double works[3]) {
  const bool finite = half_kick(i_begin, i_end);
  if (!track_energy_) return finite;
  // The ledger's sums run in grain order, as they always have (same bits). Body members move
  // with their body; their contact loads are booked through it.
  add_ledger_terms(i_begin, i_end, ledger_arrays(), works);
  return finite;
}

void Simulation::begin_ledger_step() {
  if (!track_energy_) return;
  // The last step's parts become the previous ones; the force pass overwrites the others.
  std::swap(f_pair_prev_, f_pair_);
  std::swap(t_pair_prev_, t_pair_);
  std::swap(f_wall_prev_, f_wall_);
  std::swap(t_wall_prev_, t_wall_);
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

void Simulation::add_ledger_works(const double works[3]) {
  const double q = 0.25 * dt_;
  ledger_.work_pair += q * works[0];
  ledger_.work_wall_contact += q * works[1];
  ledger_.work_gravity += q * works[2];
  ledger_.work_walls_injected += 0.5 * dt_ * (wall_power_prev_ + wall_power_);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const RigidBody& body = *bodies_[b];
    const BodyLedgerState& prev = body_prev_[b];
    ledger_.work_body_contacts += q * (prev.load + body.contact_load()) *
                                  (prev.velocity + body.generalized_velocity());
    ledger_.work_body_external += 0.5 * dt_ * (prev.external_power + body.external_power());
  }
}

void Simulation::step() {
  if (requested_threads_ > 1 && adaptive_threads_) choose_threads();
  if (threads_ > 1) {
    step_threaded();
    return;
  }
  if (!setup_done_) setup();
  begin_ledger_step();
  ++step_;  // as LAMMPS, the step counter advances before initial_integrate
  // nve/sphere initial_integrate: kick v and omega, drift x.
  double max_speed_sq = 0.0;
  if (!kick_drift(0, kick_count_, max_speed_sq)) check_finite();
  for (const auto& b : bodies_) b->initial_integrate(p_, dt_, time());
  update_lists(max_speed_sq);
  compute_forces(/*update_history=*/true);
  for (const auto& b : bodies_) b->final_integrate(p_, dt_, time());
  double works[3] = {0.0, 0.0, 0.0};
  if (!kick_ledger(0, kick_count_, works)) check_finite();
  if (track_energy_) add_ledger_works(works);
}

void Simulation::run(std::int64_t n) {
  for (std::int64_t k = 0; k < n; ++k) step();
}

void Simulation::check_finite() const {
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const char* bad = nullptr;
    // Velocities first: a non-finite velocity makes the position non-finite one drift later.
    if (!p_.v[i].allFinite()) bad = "velocity";
    else if (!p_.omega[i].allFinite()) bad = "angular velocity";
    else if (!p_.x[i].allFinite()) bad = "position";
    if (bad) {
      std::ostringstream s;
      s << "grain " << p_.id[i] << ": " << bad << " is not finite " << where(step_, time());
      throw RuntimeFailure(s.str());
    }
  }
}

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
      throw InputError("checkpoint does not match this configuration: grain " +
                       std::to_string(i) + " has id " + std::to_string(c.id[i]) +
                       ", expected " + std::to_string(p_.id[i]));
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
  for (auto* a : {&f_pair_prev_, &t_pair_prev_, &f_wall_prev_, &t_wall_prev_}) {
    a->assign(n, Vec3::Zero());
  }
  setup_done_ = true;  // no new setup: that would recompute forces without history update
}

void Simulation::reset_clock() {
  step_ = 0;
  shift_at_build_ = wall_shift();
  setup_done_ = false;
}

double Simulation::kinetic_energy_translational() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) e += 0.5 * p_.mass[i] * p_.v[i].squaredNorm();
  // A body without members (the plate lid) is invisible to the per-particle sum.
  for (const auto& b : bodies_) {
    if (b->members().empty()) e += b->kinetic_energy();
  }
  return e;
}

double Simulation::kinetic_energy_rotational() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    e += 0.5 * kSphereInertiaFactor * p_.mass[i] * p_.radius[i] * p_.radius[i] *
         p_.omega[i].squaredNorm();
  }
  return e;
}

double Simulation::gravitational_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) e -= p_.mass[i] * gravity_.dot(p_.x[i]);
  for (const auto& b : bodies_) {
    if (b->members().empty()) e += b->gravitational_energy();
  }
  return e;
}

double Simulation::elastic_energy() const {
  // Normal: U = 2/5 kn sqrt(R*) d^(5/2) = 0.4 kn a d^2; tangential spring: 1/2 kt a |s|^2.
  double e = 0.0;
  auto add = [&](double d, double reff, const Vec3& s) {
    const double a = std::sqrt(d * reff);
    e += 0.4 * mat_.kn * a * d * d + 0.5 * mat_.kt * a * s.squaredNorm();
  };
  // The pruned entries hold every touching pair of the last force pass, in list order.
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (int m = pruned_.begin(i); m < pruned_.end(i); ++m) {
      const int j = pruned_.partner(m);
      const double radsum = p_.radius[i] + p_.radius[j];
      const double r = (p_.x[i] - p_.x[j]).norm();
      if (r < radsum) {
        add(radsum - r, p_.radius[i] * p_.radius[j] / radsum, pruned_.shear(m));
      }
    }
  }
  std::vector<double> offset(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) offset[w] = wall_offset(w);
  const WallList& wl = wall_list_;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (int k = wl.begin(i); k < wl.end(i); ++k) {
      const Wall& w = walls_[wl.wall(k)];
      WallContact wc;
      if (!w.contact(p_.x[i], offset[wl.wall(k)], wc)) continue;
      const double ri = p_.radius[i];
      if (wc.rsq > ri * ri) continue;
      add(ri - std::sqrt(wc.rsq), wall_reduced_radius(ri, wc.curvature_radius), wl.shear(k));
    }
  }
  return e;
}

}  // namespace vibro
