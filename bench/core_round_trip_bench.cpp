// How long a cache line takes to go from one core to another and back: two threads hand a
// counter to each other through one shared atomic, and the time per hand-over pair is printed.
// The threaded step's cost is set by such transfers (the halo, the cross forces, the signals),
// so bench/vs_lammps_scene prints this beside thread_speedup_2. On the 2-core VM it read about
// 155 ns in some minutes and 600-700 ns in others (bench/NOTES.md, "Threads, fourth round").
// Usage: core_round_trip_bench [ROUND_TRIPS]; prints `core_round_trip_ns X`.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace {

struct alignas(64) Baton {
  std::atomic<long> value{0};
};

}  // namespace

int main(int argc, char** argv) {
  const long trips = argc > 1 ? std::atol(argv[1]) : 100000;
  if (trips < 1) {
    std::fprintf(stderr, "core_round_trip_bench: ROUND_TRIPS must be a positive count, got '%s'\n",
                 argv[1]);
    return 2;
  }
  Baton baton;
  // The partner answers each odd value with the next even one.
  std::thread partner([&] {
    for (long k = 1; k < 2 * trips; k += 2) {
      while (baton.value.load(std::memory_order_acquire) != k) {
      }
      baton.value.store(k + 1, std::memory_order_release);
    }
  });
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < 2 * trips; k += 2) {
    baton.value.store(k + 1, std::memory_order_release);
    while (baton.value.load(std::memory_order_acquire) != k + 2) {
    }
  }
  const auto stop = std::chrono::steady_clock::now();
  partner.join();
  std::printf(
      "core_round_trip_ns %.1f\n",
      std::chrono::duration<double, std::nano>(stop - start).count() / static_cast<double>(trips));
  return 0;
}
