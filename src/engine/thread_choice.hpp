#pragma once
// The adaptive thread count's decision (Simulation::choose_threads): more threads are kept only
// when clearly faster than one, since timing noise must not pick them and a wrong pick costs
// more on a loaded machine (threads wait for each other) than a missed gain.

namespace vibro::inline engine {

// Fraction of the one-thread time per step the requested count must beat.
inline constexpr double kThreadsMustBeFaster = 0.95;

// True when `threaded_s_per_step` beats `one_thread_s_per_step` by that margin; false for
// NaN timings (one thread, the safe choice).
inline bool more_threads_pay(double threaded_s_per_step, double one_thread_s_per_step) {
  return threaded_s_per_step < kThreadsMustBeFaster * one_thread_s_per_step;
}

}  // namespace vibro::engine
