#include "run/progress_line.hpp"

#include <iomanip>
#include <iostream>
#include <sstream>

namespace vibro::run {

void ProgressLine::update(std::int64_t step, double t_s) {
  if (mode_ == Mode::kOff) return;
  const auto now = Clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (mode_ == Mode::kTerminal ? (since_last < 0.5 && step != total_)
                               : (since_last < log_every_ || step == total_)) {
    return;  // the log's last word is the run's summary line
  }
  last_ = now;
  // The rate of this process's steps: a resumed run did the ones before first_ earlier.
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double done = static_cast<double>(step - first_);
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double left_s = rate > 0 ? static_cast<double>(total_ - step) / rate : 0.0;
  if (mode_ == Mode::kTerminal) {
    std::cerr << "\rstep " << step << "/" << total_ << "  t = " << std::setprecision(4) << t_s
              << " s  " << std::setprecision(3) << rate << " steps/s  ETA " << std::setprecision(3)
              << left_s << " s   " << std::flush;
    if (step == total_) std::cerr << "\n";
    return;
  }
  std::ostringstream line;
  line << "vibro dem: step " << step << " of " << total_ << " (" << std::fixed
       << std::setprecision(1) << 100.0 * static_cast<double>(step) / static_cast<double>(total_)
       << " %), t = " << std::defaultfloat << std::setprecision(6) << t_s << " s, "
       << std::setprecision(3) << rate << " steps/s, about " << std::setprecision(3) << left_s
       << " s left\n";
  std::cerr << line.str() << std::flush;
}

void ProgressLine::phase(const std::string& name, double fraction) {
  if (mode_ == Mode::kOff) return;
  if (mode_ == Mode::kTerminal) {
    std::cerr << "\r" << name << " " << std::setprecision(3) << 100.0 * fraction << " %   "
              << std::flush;
    return;
  }
  const auto now = Clock::now();
  if (std::chrono::duration<double>(now - last_).count() < log_every_) return;
  last_ = now;
  std::ostringstream line;
  line << "vibro dem: preparing: " << name << " " << std::fixed << std::setprecision(1)
       << 100.0 * fraction << " %\n";
  std::cerr << line.str() << std::flush;
}

}  // namespace vibro::run
