#pragma once
// Tools on the stroboscopic (return) map of a periodically driven system: the state sampled once
// per drive period. A periodic orbit of period p drive periods is a p-cycle of this map; anything
// else (quasi-periodic or chaotic motion) is classified as irregular.
#include <array>
#include <cstddef>
#include <vector>

namespace vibro::twoblock {

using ReturnMapPoint = std::array<double, 4>;  // state made dimensionless by the motion's scales

// Smallest p in [1, max_period] such that |y_n - y_{n-p}|_inf < threshold for every n in the last
// `window` samples (window >= p). Returns 0 when there is none.
int detect_orbit_period(const std::vector<ReturnMapPoint>& samples, int max_period,
                        double threshold, std::size_t window);

// Mean and standard error of the mean of a per-period series from non-overlapping batch means,
// which accounts for correlation between consecutive periods as long as a batch is longer than
// the correlation time.
struct BatchEstimate {
  double mean = 0.0;
  double standard_error = 0.0;
};
BatchEstimate batch_mean(const std::vector<double>& series, std::size_t first, int batch_count);

}  // namespace vibro::twoblock
