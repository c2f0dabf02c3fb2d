#pragma once
// A fixed team of threads that runs one function on every member, with a barrier inside.
// Hand-written rather than OpenMP: a time step lasts tens of microseconds and needs several
// barriers, so waiting threads must spin briefly (a futex wake costs about as much as a step),
// but on a shared machine a thread that spins while its partner is descheduled wastes the core
// (libgomp's spin count is fixed when the program starts and cannot be set per run). Here a
// waiter spins for a bounded time, then sleeps on the atomic (C++20 atomic wait, a futex).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

namespace vibro::inline engine::inline detail {

class ThreadTeam {
 public:
  // `threads` members in all, the calling thread included; `slots` one-way signals (post,
  // await); spin_iterations bounds the busy wait of a waiting member before it sleeps.
  explicit ThreadTeam(int threads, int slots = 0, int spin_iterations = 20000);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  int size() const { return size_; }
  // Runs job(tid) on every member (the caller is tid 0) and returns when all have finished.
  void run(const std::function<void(int)>& job);
  // All members of the running job meet here.
  void barrier();
  // One-way signals within the running job: post(slot) marks `slot` done for this job, and
  // await(slot) returns once it is (slots 0 .. slots-1, each posted at most once a job).
  void post(int slot);
  void await(int slot) const;

 private:
  struct alignas(64) Flag {
    std::atomic<std::uint32_t> value{0};
  };
  void worker(int tid);
  void wait_until_changed(std::atomic<std::uint32_t>& a, std::uint32_t old) const;

  int size_;
  int spin_;
  std::vector<std::thread> workers_;
  Flag job_generation_;
  Flag barrier_count_;
  Flag barrier_generation_;
  Flag done_count_;
  std::unique_ptr<Flag[]> posted_;  // per slot: the job generation it was last posted in
  const std::function<void(int)>* job_ = nullptr;
  bool stop_ = false;
};

}  // namespace vibro::engine::detail
