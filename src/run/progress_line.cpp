#include "run/progress_line.hpp"

#include <iomanip>
#include <iostream>

namespace vibro::run {

void ProgressLine::update(std::int64_t step, double t_s, Clock::time_point start) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (now - last_ < std::chrono::milliseconds(500) && step != total_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start).count();
  const double rate = elapsed > 0 ? static_cast<double>(step) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - step) / rate : 0.0;
  std::cerr << "\rstep " << step << "/" << total_ << "  t = " << std::setprecision(4) << t_s
            << " s  " << std::setprecision(3) << rate << " steps/s  ETA " << std::setprecision(3)
            << eta << " s   " << std::flush;
  if (step == total_) std::cerr << "\n";
}

}  // namespace vibro::run
