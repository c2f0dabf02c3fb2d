#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "contact/hertz_history.hpp"
#include "contact/hertz_history_batch.hpp"
#include "core/errors.hpp"
#include "engine/detail/kick_kernels.hpp"

namespace vibro::inline engine {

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
      prune_margin_(
          std::min(s.prune_margin_m > 0.0 ? s.prune_margin_m : prune_margin_for(s.dt_s), s.skin_m)),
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
  for (auto* a : {&f_pair_, &t_pair_, &f_wall_, &t_wall_, &f_pair_prev_, &t_pair_prev_,
                  &f_wall_prev_, &t_wall_prev_}) {
    a->assign(n, Vec3::Zero());
  }
}

double Simulation::wall_offset(std::size_t w) const {
  if (wall_body_[w] >= 0) return bodies_[wall_body_[w]]->wall_shift_z();
  return walls_[w].moving ? wall_shift() : 0.0;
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

KickFactors Simulation::kick_factors(std::size_t c) const {
  if (kick_uniform_) return KickFactors{nullptr, nullptr, kick_v3_[0], kick_w3_[0]};
  return KickFactors{kick_v3_.data() + c, kick_w3_.data() + c, 0.0, 0.0};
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

LedgerKickArrays Simulation::ledger_kick_arrays() {
  auto c = [](const std::vector<Vec3>& a) { return a.data()->data(); };
  auto m = [](std::vector<Vec3>& a) { return a.data()->data(); };
  LedgerKickArrays a{m(p_.v),
                     m(p_.omega),
                     m(p_.f),
                     m(p_.torque),
                     c(f_pair_),
                     m(f_pair_prev_),
                     c(t_pair_),
                     m(t_pair_prev_),
                     c(f_wall_),
                     c(f_wall_prev_),
                     c(t_wall_),
                     c(t_wall_prev_),
                     gravity_uniform_ ? nullptr : gravity3_.data(),
                     ledger_free3_.empty() ? nullptr : ledger_free3_.data()};
  if (gravity_uniform_) std::copy(gravity3_.begin(), gravity3_.begin() + 3, a.gravity3);
  return a;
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
  compute_forces(/*update_history=*/true, /*sum_free=*/false);
  for (const auto& b : bodies_) b->final_integrate(p_, dt_, time());
  LedgerLanes lanes;
  if (!kick_ledger(0, kick_count_, lanes)) check_finite();
  if (track_energy_) add_ledger_works(lanes);
  pair_prev_clear_ = track_energy_;
}

void Simulation::run(std::int64_t n) {
  for (std::int64_t k = 0; k < n; ++k) step();
}

void Simulation::check_finite() const {
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const char* bad = nullptr;
    // Velocities first: a non-finite velocity makes the position non-finite one drift later.
    if (!p_.v[i].allFinite())
      bad = "velocity";
    else if (!p_.omega[i].allFinite())
      bad = "angular velocity";
    else if (!p_.x[i].allFinite())
      bad = "position";
    if (bad) {
      std::ostringstream s;
      s << "grain " << p_.id[i] << ": " << bad << " is not finite " << where(step_, time());
      throw RuntimeFailure(s.str());
    }
  }
}

void Simulation::reset_clock() {
  step_ = 0;
  shift_at_build_ = wall_shift();
  setup_done_ = false;
}

}  // namespace vibro::engine
