#include "engine/detail/thread_team.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define VIBRO_PAUSE() _mm_pause()
#else
#define VIBRO_PAUSE() std::this_thread::yield()
#endif

namespace vibro::inline engine::inline detail {

ThreadTeam::ThreadTeam(int threads, int slots, int spin_iterations)
    : size_(threads < 1 ? 1 : threads),
      spin_(spin_iterations),
      posted_(std::make_unique<Flag[]>(static_cast<std::size_t>(slots < 0 ? 0 : slots))) {
  for (int t = 1; t < size_; ++t) workers_.emplace_back([this, t]() { worker(t); });
}

ThreadTeam::~ThreadTeam() {
  stop_ = true;
  job_generation_.value.fetch_add(1, std::memory_order_release);
  job_generation_.value.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadTeam::wait_until_changed(std::atomic<std::uint32_t>& a, std::uint32_t old) const {
  for (int k = 0; k < spin_; ++k) {
    if (a.load(std::memory_order_acquire) != old) return;
    VIBRO_PAUSE();
  }
  while (a.load(std::memory_order_acquire) == old) a.wait(old, std::memory_order_acquire);
}

void ThreadTeam::worker(int tid) {
  std::uint32_t seen = 0;
  for (;;) {
    wait_until_changed(job_generation_.value, seen);
    seen = job_generation_.value.load(std::memory_order_acquire);
    if (stop_) return;
    (*job_)(tid);
    done_count_.value.fetch_add(1, std::memory_order_acq_rel);
    done_count_.value.notify_all();
  }
}

void ThreadTeam::run(const std::function<void(int)>& job) {
  if (size_ == 1) {
    job(0);
    return;
  }
  job_ = &job;
  done_count_.value.store(0, std::memory_order_relaxed);
  job_generation_.value.fetch_add(1, std::memory_order_release);
  job_generation_.value.notify_all();
  job(0);
  const auto others = static_cast<std::uint32_t>(size_ - 1);
  for (;;) {
    const std::uint32_t done = done_count_.value.load(std::memory_order_acquire);
    if (done == others) break;
    wait_until_changed(done_count_.value, done);
  }
}

void ThreadTeam::barrier() {
  if (size_ == 1) return;
  const std::uint32_t gen = barrier_generation_.value.load(std::memory_order_acquire);
  if (barrier_count_.value.fetch_add(1, std::memory_order_acq_rel) ==
      static_cast<std::uint32_t>(size_ - 1)) {
    barrier_count_.value.store(0, std::memory_order_relaxed);
    barrier_generation_.value.fetch_add(1, std::memory_order_release);
    barrier_generation_.value.notify_all();
    return;
  }
  wait_until_changed(barrier_generation_.value, gen);
}

void ThreadTeam::post(int slot) {
  std::atomic<std::uint32_t>& a = posted_[static_cast<std::size_t>(slot)].value;
  a.store(job_generation_.value.load(std::memory_order_relaxed), std::memory_order_release);
  a.notify_all();
}

void ThreadTeam::await(int slot) const {
  // The generation only grows, and a member reads the running job's (set before it started).
  const std::uint32_t job = job_generation_.value.load(std::memory_order_relaxed);
  std::atomic<std::uint32_t>& a = posted_[static_cast<std::size_t>(slot)].value;
  for (;;) {
    const std::uint32_t seen = a.load(std::memory_order_acquire);
    if (seen == job) return;
    wait_until_changed(a, seen);
  }
}

}  // namespace vibro::engine::detail
