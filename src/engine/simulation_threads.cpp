// The threaded time step. The team runs the whole step with barriers between phases; every
// per-grain sum and every global sum is formed in the serial step's order (per-entry results,
// then per-grain gathers and list-order sums), so a run gives the same bits for any thread
// count: threads change the speed, never the result.
#include <algorithm>
#include <chrono>
#include <exception>

#include "core/errors.hpp"
#include "engine/simulation.hpp"
#include "engine/thread_choice.hpp"

namespace vibro {

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Steps per timing window, and steps between two timings of the thread counts.
constexpr std::int64_t kProbeSteps = 400;
constexpr std::int64_t kProbeEvery = 40000;

}  // namespace

void Simulation::set_threads(int threads) {
  if (threads < 1) throw InputError("threads must be at least 1, got " + std::to_string(threads));
  requested_threads_ = threads;
  team_.reset();
  thread_blocks_.clear();
  if (threads > 1) {
    team_ = std::make_unique<ThreadTeam>(threads);
    for (int k = 0; k < threads; ++k) thread_blocks_.push_back(std::make_unique<ContactBlock>());
  }
  next_probe_step_ = step_;
  probe_phase_ = 0;
  activate_threads(threads);
}

void Simulation::activate_threads(int threads) {
  threads_ = threads;
  parts_.assign(static_cast<std::size_t>(threads_), ThreadPart{});
  // The threaded pass needs the per-partner index and the owner cut of a fresh pruning
  // (pruning is exact at any step, so re-pruning changes nothing).
  pruned_valid_ = false;
  wall_zero_pending_ = 2;  // the wall-force arrays may be stale after direct passes
  if (setup_done_) prune_pairs();
}

void Simulation::choose_threads() {
  // Phase 0: due for a timing; 1: timing the requested count; 2: timing one thread. The
  // requested count goes first: the first window after a start or a resume runs on cold caches
  // and fresh lists, and that bias must favour one thread, the safe choice. (Timed the other way
  // round, a one-thread window at the start of the bench scene took 0.214 ms a step against
  // 0.176 ms later, and two threads, at 0.24 ms a step, were picked for the whole run.)
  if (probe_phase_ == 0) {
    if (step_ < next_probe_step_) return;
    activate_threads(requested_threads_);
    probe_phase_ = 1;
    probe_left_ = kProbeSteps;
    probe_start_s_ = now_s();
    return;
  }
  if (--probe_left_ > 0) return;
  const double per_step = (now_s() - probe_start_s_) / static_cast<double>(kProbeSteps);
  if (probe_phase_ == 1) {
    threaded_s_per_step_ = per_step;
    activate_threads(1);
    probe_phase_ = 2;
    probe_left_ = kProbeSteps;
    probe_start_s_ = now_s();
    return;
  }
  if (more_threads_pay(threaded_s_per_step_, per_step)) activate_threads(requested_threads_);
  probe_phase_ = 0;
  next_probe_step_ = step_ + kProbeEvery;
}

std::size_t Simulation::chunk_begin(std::size_t n, int tid) const {
  return n * static_cast<std::size_t>(tid) / static_cast<std::size_t>(threads_);
}

bool Simulation::kick_ledger_terms(std::size_t i_begin, std::size_t i_end) {
  const bool finite = half_kick(i_begin, i_end);
  if (!track_energy_) return finite;
  const LedgerArrays arrays = ledger_arrays();
  for (std::size_t i = i_begin; i < i_end; ++i) {
    if (body_of_[i] < 0) grain_ledger_terms(arrays, i, ledger_terms_.data() + 3 * i);
  }
  return finite;
}

void Simulation::forces_threaded(int tid, bool update_history) {
  ThreadPart& part = parts_[tid];
  part.pairs = OverlapStats{};
  part.walls = OverlapStats{};
  pair_range_to_entries(static_cast<std::size_t>(pair_cut_[tid]),
                        static_cast<std::size_t>(pair_cut_[tid + 1]), update_history,
                        *thread_blocks_[tid], part.pairs);
  wall_range(static_cast<std::size_t>(wall_cut_[tid]), static_cast<std::size_t>(wall_cut_[tid + 1]),
             update_history, *thread_blocks_[tid], part.walls, nullptr, /*per_entry=*/true);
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
  // them (entries without a contribution hold +0).
  double power = 0.0;
  std::fill(wall_reaction_.begin(), wall_reaction_.end(), 0.0);
  for (const int i : wall_list_.grains()) {
    for (int k = wall_list_.begin(i); k < wall_list_.end(i); ++k) {
      const int w = wall_list_.wall(k);
      if (wall_body_[w] < 0) {
        power += wall_entry_power_[k];
      } else {
        wall_reaction_[w] -= wall_entry_reaction_[k];
      }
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
  const std::size_t nk = kick_count_, n = p_.size();
  if (track_energy_) ledger_terms_.resize(3 * n);
  std::exception_ptr error;
  bool stop = false;
  team_->run([&](int tid) {
    ThreadPart& part = parts_[tid];
    part.max_speed_sq = 0.0;
    part.finite = kick_drift(chunk_begin(nk, tid), chunk_begin(nk, tid + 1), part.max_speed_sq);
    team_->barrier();
    if (tid == 0) {
      // Serial: bodies, list decisions, wall offsets.
      try {
        double max_speed_sq = 0.0;
        bool finite = true;
        for (const ThreadPart& q : parts_) {
          max_speed_sq = std::max(max_speed_sq, q.max_speed_sq);
          finite = finite && q.finite;
        }
        if (!finite) check_finite();
        for (const auto& b : bodies_) b->initial_integrate(p_, dt_, time());
        update_lists(max_speed_sq);
        update_wall_offsets();
        if (wall_zero_pending_ > 0) {
          std::fill(f_wall_.begin(), f_wall_.end(), Vec3::Zero());
          std::fill(t_wall_.begin(), t_wall_.end(), Vec3::Zero());
          --wall_zero_pending_;
        }
        const std::size_t entries = n == 0 ? 0 : static_cast<std::size_t>(wall_list_.end(n - 1));
        wall_entry_power_.resize(entries);
        wall_entry_reaction_.resize(entries);
        wall_reaction_.assign(walls_.size(), 0.0);
      } catch (...) {
        error = std::current_exception();
        stop = true;
      }
    }
    team_->barrier();
    if (stop) return;
    forces_threaded(tid, /*update_history=*/true);
    team_->barrier();
    const std::size_t g0 = static_cast<std::size_t>(gather_cut_[tid]);
    const std::size_t g1 = static_cast<std::size_t>(gather_cut_[tid + 1]);
    gather_pair_forces(g0, g1);
    sum_forces(g0, g1);
    team_->barrier();
    if (tid == 0) {
      try {
        finish_forces_threaded();
        for (const auto& b : bodies_) b->final_integrate(p_, dt_, time());
      } catch (...) {
        error = std::current_exception();
        stop = true;
      }
    }
    team_->barrier();
    if (stop) return;
    part.finite = kick_ledger_terms(chunk_begin(nk, tid), chunk_begin(nk, tid + 1));
  });
  if (error) std::rethrow_exception(error);
  for (const ThreadPart& q : parts_) {
    if (!q.finite) check_finite();
  }
  if (track_energy_) {
    // Grain order, as the serial kick adds them.
    double works[3] = {0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < nk; ++i) {
      if (body_of_[i] >= 0) continue;
      works[0] += ledger_terms_[3 * i];
      works[1] += ledger_terms_[3 * i + 1];
      works[2] += ledger_terms_[3 * i + 2];
    }
    add_ledger_works(works);
  }
}

}  // namespace vibro
