// The threaded time step. Each thread owns a contiguous range of particles for every pass, and
// the main thread (which also runs the serial section: bodies, list decisions) owns the last,
// which holds the bodies' members. Every per-grain sum and every global sum is formed in the
// serial step's order (pairs across a cut are computed once by their owner's thread and added
// to the partner's sum first, as the serial loop over owners does; wall power, reactions and
// ledger summed in list and grain order), so a run gives the same bits for any thread count
// and any cuts: threads change the speed, never the result.
#include <algorithm>
#include <chrono>
#include <exception>

#include "core/errors.hpp"
#include "engine/simulation.hpp"
#include "engine/thread_choice.hpp"

namespace vibro::inline engine {

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The timing of the thread counts: one thread, the requested count, one thread again, each
// timed window after an untimed warm-up of its count (a switch of the count moves the ranges'
// data between the cores' caches: timed at once, the window after it pays for that move; the
// requested count's shares, kept from the last probe, also adjust in its warm-up). The
// requested count is kept only if it beats the faster one-thread window by 5 %: a window slowed
// by another job (this VM's runs vary by up to 2x from one second to the next) then leans to one
// thread, the safe choice. On a loaded machine only the steps with the requested count cost
// more than one thread would, and a count far slower than one thread is dropped before its
// windows end.
constexpr std::int64_t kWarmSteps = 100;
constexpr std::int64_t kProbeSteps = 300;
constexpr std::int64_t kProbeEvery = 40000;

// Steps a range must have been timed for before its share of the work is adjusted.
constexpr std::int64_t kMinTimedSteps = 8;

}  // namespace

void Simulation::set_threads(int threads) {
  if (threads < 1) throw InputError("threads must be at least 1, got " + std::to_string(threads));
  if (threads != requested_threads_) {
    shares_pinned_ = false;  // shares belong to a thread count
    range_share_.clear();
  }
  requested_threads_ = threads;
  team_.reset();
  thread_blocks_.clear();
  if (threads > 1) {
    // Slots: range r's cross entries computed (r), range r's forces summed (threads + r).
    team_ = std::make_unique<ThreadTeam>(threads, 2 * threads);
    for (int k = 0; k < threads; ++k) thread_blocks_.push_back(std::make_unique<ContactBlock>());
  }
  next_probe_step_ = step_;
  probe_phase_ = 0;
  activate_threads(threads);
}

void Simulation::pin_range_shares(std::vector<double> shares) {
  if (shares.size() != static_cast<std::size_t>(requested_threads_)) {
    throw InputError("pin_range_shares: " + std::to_string(shares.size()) + " shares for " +
                     std::to_string(requested_threads_) + " threads");
  }
  double total = 0.0;
  for (const double share : shares) {
    if (!(share > 0.0)) throw InputError("a thread's share of the work must be positive");
    total += share;
  }
  for (double& share : shares) share /= total;
  range_share_ = std::move(shares);
  shares_pinned_ = true;
  if (setup_done_ && threads_ > 1) prune_pairs();
}

void Simulation::activate_threads(int threads) {
  threads_ = threads;
  parts_.assign(static_cast<std::size_t>(threads_), ThreadPart{});
  // The shares learnt (or pinned) for this count are kept across the adaptive choice's
  // switches, so that its timing window of N threads starts balanced.
  if (threads_ > 1 && range_share_.size() != static_cast<std::size_t>(threads_)) {
    range_share_.assign(static_cast<std::size_t>(threads_), 1.0 / threads_);
  }
  // The threaded pass needs the cuts, cross entries and halo of a fresh pruning
  // (pruning is exact at any step, so re-pruning changes nothing).
  pruned_valid_ = false;
  if (setup_done_) prune_pairs();
}

void Simulation::choose_threads() {
  // Phases: 0 due for a probe at next_probe_step_; then warm-up and window of one thread (1, 2),
  // of the requested count (3, 4) and of one thread again (5, 6). (A first window of two threads
  // timed straight after a start, on cold caches and equal shares, took 0.109 ms a step against
  // 0.08 later, and one thread was kept where two were 1.5x faster; a one-thread window timed
  // straight after two threads made two threads look 5 % better than they were, and they were
  // kept at 0.93x: bench/NOTES.md, "Threads, fourth round".)
  if (probe_phase_ == 0) {
    if (step_ < next_probe_step_) return;
    activate_threads(1);
    probe_phase_ = 1;
    probe_left_ = kWarmSteps;
    probe_start_s_ = now_s();
    return;
  }
  if (probe_phase_ == 3 || probe_phase_ == 4) {
    // A count far slower than one thread (a loaded machine: 6x at one busy core) is dropped
    // before its windows end; the warm-up may be cold, so it gets twice one thread's time.
    const double limit = probe_phase_ == 3 ? 2.0 * static_cast<double>(kWarmSteps)
                                           : 1.5 * static_cast<double>(kProbeSteps);
    if (now_s() - probe_start_s_ > limit * single_s_per_step_) {
      activate_threads(1);
      probe_phase_ = 0;
      next_probe_step_ = step_ + kProbeEvery;
      return;
    }
  }
  if (--probe_left_ > 0) return;
  const double per_step = (now_s() - probe_start_s_) / static_cast<double>(kProbeSteps);
  switch (probe_phase_) {
    case 2:
      single_s_per_step_ = per_step;
      activate_threads(requested_threads_);
      break;
    case 4:
      threaded_s_per_step_ = per_step;
      activate_threads(1);
      break;
    case 6: {
      const double single = std::min(single_s_per_step_, per_step);
      if (more_threads_pay(threaded_s_per_step_, single)) activate_threads(requested_threads_);
      probe_phase_ = 0;
      next_probe_step_ = step_ + kProbeEvery;
      return;
    }
    default:  // a warm-up ended
      break;
  }
  ++probe_phase_;
  probe_left_ = probe_phase_ % 2 == 1 ? kWarmSteps : kProbeSteps;
  probe_start_s_ = now_s();
}

void Simulation::set_range_cuts() {
  const std::size_t n = p_.size();
  const std::size_t ranges = static_cast<std::size_t>(threads_);
  // Shares from the measured times: range r did share_r of the estimated work in busy_r
  // seconds a step; the new shares equalise the times at those rates (half way, against noise).
  bool timed = !shares_pinned_;
  for (const ThreadPart& q : parts_)
    timed = timed && q.busy_steps >= kMinTimedSteps && q.busy_s > 0;
  if (timed) {
    std::vector<double> rate(ranges);
    double total = 0.0;
    for (std::size_t r = 0; r < ranges; ++r) {
      rate[r] = range_share_[r] * static_cast<double>(parts_[r].busy_steps) / parts_[r].busy_s;
      total += rate[r];
    }
    double sum = 0.0;
    for (std::size_t r = 0; r < ranges; ++r) {
      range_share_[r] = std::clamp(0.5 * (range_share_[r] + rate[r] / total), 0.02, 0.98);
      sum += range_share_[r];
    }
    for (double& share : range_share_) share /= sum;
  }
  for (ThreadPart& q : parts_) q.busy_s = 0.0, q.busy_steps = 0;
  // The estimated work of a particle: its pair candidates, its wall candidates (a wall contact
  // costs about two pair candidates) and its own updates.
  auto cost = [&](std::size_t i) {
    return double(pruned_.end(i) - pruned_.begin(i)) +
           2.0 * double(wall_list_.end(i) - wall_list_.begin(i)) + 2.0;
  };
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) total += cost(i);
  range_cut_.assign(ranges + 1, static_cast<int>(n));
  range_cut_[0] = 0;
  double sum = 0.0, target = total * range_share_[0];
  std::size_t next = 1;
  for (std::size_t i = 0; i < n && next < ranges; ++i) {
    while (next < ranges && sum >= target) {
      range_cut_[next] = static_cast<int>(i);
      target += total * range_share_[next++];
    }
    sum += cost(i);
  }
  cross_entries_.resize(ranges);
  cross_halo_slot_.resize(ranges);
  halo_particle_.resize(ranges);
  halo_body_.resize(ranges);
  halo_state_.resize(ranges);
  std::vector<int> slot_of(n, -1);
  const int* partner = pruned_.partners();
  for (std::size_t r = 0; r < ranges; ++r) {
    std::vector<int>& cross = cross_entries_[r];
    std::vector<int>& slots = cross_halo_slot_[r];
    std::vector<int>& halo = halo_particle_[r];
    cross.clear();
    slots.clear();
    halo.clear();
    const int hi = range_cut_[r + 1];
    for (int e = pruned_.begin(static_cast<std::size_t>(range_cut_[r])); e < pruned_.begin(hi);
         ++e) {
      const int j = partner[e];
      if (j < hi) continue;
      int& slot = slot_of[static_cast<std::size_t>(j)];
      if (slot < 0) {
        slot = static_cast<int>(halo.size());
        halo.push_back(j);
      }
      cross.push_back(e);
      slots.push_back(slot);
    }
    for (const int j : halo) slot_of[static_cast<std::size_t>(j)] = -1;
    std::vector<int>& halo_body = halo_body_[r];
    halo_body.assign(halo.size(), -1);
    for (std::size_t s = 0; s < halo.size(); ++s) {
      const int b = body_of_[static_cast<std::size_t>(halo[s])];
      if (b >= 0 && body_gives_member_state_[static_cast<std::size_t>(b)]) halo_body[s] = b;
    }
    halo_state_[r].resize(9 * halo.size());
  }
}

bool Simulation::kick_ledger_terms(std::size_t i_begin, std::size_t i_end) {
  if (!track_energy_) return half_kick(i_begin, i_end);
  return ledger_kick_flat(3 * i_begin, 3 * i_end, ledger_kick_arrays(), kick_factors(0), nullptr,
                          ledger_products_.data()) == 0;
}

double Simulation::forces_threaded(int r, bool update_history) {
  ThreadPart& part = parts_[static_cast<std::size_t>(r)];
  ContactBlock& block = *thread_blocks_[static_cast<std::size_t>(r)];
  const std::size_t lo = static_cast<std::size_t>(range_cut_[static_cast<std::size_t>(r)]);
  const std::size_t hi = static_cast<std::size_t>(range_cut_[static_cast<std::size_t>(r) + 1]);
  part.pairs = OverlapStats{};
  part.walls = OverlapStats{};
  // The cross entries first, so that the later ranges wait as little as possible.
  if (r + 1 < threads_) {
    cross_pair_pass(r, update_history, block);
    team_->post(r);
  }
  part.wall_terms.clear();
  // Kept apart (the ledger), the wall part goes first, while earlier ranges may still be on
  // their cross entries; formed in place it is added after the pairs, as in one pass.
  const bool direct = direct_forces();
  if (!direct) wall_range(lo, hi, update_history, block, part.walls, nullptr, &part.wall_terms);
  zero_pair_targets(lo, hi);
  const double wait_start_s = r > 0 ? now_s() : 0.0;
  for (int q = 0; q < r; ++q) team_->await(q);
  const double waited_s = r > 0 ? now_s() - wait_start_s : 0.0;
  add_incoming_cross(r);
  pair_range_impl<true>(lo, hi, update_history, block, part.pairs, &part.cross);
  if (direct) {
    wall_range(lo, hi, update_history, block, part.walls, nullptr, &part.wall_terms);
  } else {
    sum_member_forces(lo, hi);
  }
  return waited_s;
}

namespace {

// Thread-order merge: the first strictly worst overlap wins, as in one pass over all grains.
void merge(const Simulation::OverlapStats& in, Simulation::OverlapStats& out) {
  out.touching += in.touching;
  if (in.worst_ratio > out.worst_ratio) {
    out.worst_ratio = in.worst_ratio;
    out.worst_i = in.worst_i;
    out.worst_j = in.worst_j;
    out.worst_wall = in.worst_wall;
  }
}

}  // namespace

void Simulation::finish_forces_threaded() {
  OverlapStats pairs, walls;
  for (const ThreadPart& part : parts_) {
    merge(part.pairs, pairs);
    merge(part.walls, walls);
  }
  pair_contacts_ = pairs.touching;
  check_pair_overlap(pairs);
  // The drive's power and the carried walls' reactions, in list order as the serial pass adds
  // them (the ranges are consecutive in grain order).
  double power = 0.0;
  std::fill(wall_reaction_.begin(), wall_reaction_.end(), 0.0);
  for (const ThreadPart& part : parts_) {
    const WallTerms& terms = part.wall_terms;
    for (const double p : terms.power) power += p;
    for (std::size_t c = 0; c < terms.reaction_z.size(); ++c) {
      wall_reaction_[static_cast<std::size_t>(terms.reaction_wall[c])] -= terms.reaction_z[c];
    }
  }
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (wall_body_[w] >= 0) bodies_[wall_body_[w]]->set_wall_reaction_z(wall_reaction_[w]);
  }
  wall_contacts_ = walls.touching;
  wall_power_ = power;
  check_wall_overlap(walls);
}

void Simulation::step_threaded() {
  if (!setup_done_) setup();
  begin_ledger_step();
  ++step_;
  ++multithreaded_steps_;
  const std::size_t nk = kick_count_, n = p_.size();
  if (track_energy_) ledger_products_.resize(9 * n);
  std::exception_ptr error;
  bool stop = false;
  team_->run([&](int tid) {
    // The main thread takes the last range: the members its serial section moves.
    const int r = threads_ - 1 - tid;
    const bool last = tid == 0;
    ThreadPart& part = parts_[static_cast<std::size_t>(r)];
    auto kick_range = [&](std::size_t& k0, std::size_t& k1) {
      k0 = std::min(static_cast<std::size_t>(range_cut_[static_cast<std::size_t>(r)]), nk);
      k1 = std::min(static_cast<std::size_t>(range_cut_[static_cast<std::size_t>(r) + 1]), nk);
    };
    std::size_t k0 = 0, k1 = 0;
    kick_range(k0, k1);
    part.max_speed_sq = 0.0;
    part.finite = kick_drift(k0, k1, part.max_speed_sq);
    // The kicked particles' part of the exact displacement test, where this range's state is
    // (unless body members are among them: their bodies move them after this).
    const bool kicked_are_free = kick_count_ + members_.size() == n;
    part.max_disp_sq = exact_test_due_ && kicked_are_free ? max_displacement_sq(k0, k1, 0.0) : -1.0;
    team_->barrier();
    if (last) {
      // Serial: bodies, list decisions (a pruning may move the cuts), wall offsets.
      try {
        double max_speed_sq = 0.0, kicked_disp_sq = -1.0;
        bool finite = true;
        for (const ThreadPart& q : parts_) {
          max_speed_sq = std::max(max_speed_sq, q.max_speed_sq);
          kicked_disp_sq = std::max(kicked_disp_sq, q.max_disp_sq);
          finite = finite && q.finite;
        }
        if (!finite) check_finite();
        for (const auto& b : bodies_) b->initial_integrate(p_, dt_, time());
        update_lists(max_speed_sq, kicked_disp_sq);
        update_wall_offsets();
        if (wall_zero_pending_ > 0 && !direct_forces()) {
          std::fill(f_wall_.begin(), f_wall_.end(), Vec3::Zero());
          std::fill(t_wall_.begin(), t_wall_.end(), Vec3::Zero());
          --wall_zero_pending_;
        }
        wall_reaction_.assign(walls_.size(), 0.0);
      } catch (...) {
        error = std::current_exception();
        stop = true;
      }
    }
    team_->barrier();
    if (stop) return;
    kick_range(k0, k1);  // the cuts may have moved
    const double start_s = now_s();
    double waited_s = forces_threaded(r, /*update_history=*/true);
    if (!last) {
      team_->post(threads_ + r);
    } else {
      // The global sums and the bodies need every range's forces; the other threads go on
      // to their kicks meanwhile (grains do not depend on the bodies' second half).
      const double wait_start_s = now_s();
      for (int q = 0; q < threads_ - 1; ++q) team_->await(threads_ + q);
      waited_s += now_s() - wait_start_s;
      try {
        finish_forces_threaded();
        for (const auto& b : bodies_) b->final_integrate(p_, dt_, time());
      } catch (...) {
        error = std::current_exception();
      }
    }
    part.finite = kick_ledger_terms(k0, k1);
    part.busy_s += now_s() - start_s - waited_s;
    ++part.busy_steps;
  });
  if (error) std::rethrow_exception(error);
  pair_clear_ = false;  // the ranges' pair passes have summed into it
  pair_prev_clear_ = track_energy_;
  for (const ThreadPart& q : parts_) {
    if (!q.finite) check_finite();
  }
  if (track_energy_) {
    // The same lanes, in the same order, as the serial kick adds them.
    LedgerLanes lanes;
    ledger_lanes_of_products(3 * nk, ledger_products_.data(), lanes);
    add_ledger_works(lanes);
  }
}

}  // namespace vibro::engine
