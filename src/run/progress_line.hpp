#pragma once
// The live progress line of a run on a terminal: step, simulated time, rate and time left,
// redrawn at most twice a second on stderr.
#include <chrono>
#include <cstdint>

namespace vibro::run {

using Clock = std::chrono::steady_clock;

class ProgressLine {
 public:
  ProgressLine(bool enabled, std::int64_t total) : enabled_(enabled), total_(total) {}
  // `start`: when the loop that counts `step` began (the rate is measured from there).
  void update(std::int64_t step, double t_s, Clock::time_point start);

 private:
  bool enabled_;
  std::int64_t total_;
  Clock::time_point last_{};
};

}  // namespace vibro::run
