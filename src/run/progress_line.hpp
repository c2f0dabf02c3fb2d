#pragma once
// A run's progress on stderr: on a terminal a live line (step, simulated time, rate, time
// left) redrawn at most twice a second; in a log (stderr not a terminal, `vibro dem
// --progress-every S`) one full line every S seconds of wall time, so that a job's log says
// how far a long run is; the same for the preparation's phases.
#include <chrono>
#include <cstdint>
#include <string>

namespace vibro::run {

using Clock = std::chrono::steady_clock;

class ProgressLine {
 public:
  enum class Mode { kOff, kTerminal, kLog };
  // The mode for stderr on a terminal or not, with the log's interval (0: none).
  static Mode mode_for(bool terminal, double log_every_s) {
    return terminal ? Mode::kTerminal : log_every_s > 0 ? Mode::kLog : Mode::kOff;
  }
  // Steps first_step + 1 .. total are counted from `start`; log_every_s: the log mode's interval.
  ProgressLine(Mode mode, std::int64_t first_step, std::int64_t total, Clock::time_point start,
               double log_every_s = 0.0)
      : mode_(mode),
        first_(first_step),
        total_(total),
        start_(start),
        last_(start),
        log_every_(log_every_s) {}
  void update(std::int64_t step, double t_s);
  // The preparation's phase and the share of it done: on a terminal redrawn at every call, in a
  // log a line every log_every_s.
  void phase(const std::string& name, double fraction);

 private:
  Mode mode_;
  std::int64_t first_, total_;
  Clock::time_point start_, last_;
  double log_every_;
};

}  // namespace vibro::run
