#include "twoblock/return_map.hpp"

#include <algorithm>
#include <cmath>

namespace vibro::twoblock {

int detect_orbit_period(const std::vector<ReturnMapPoint>& samples, int max_period,
                        double threshold, std::size_t window) {
  const std::size_t n = samples.size();
  for (int p = 1; p <= max_period; ++p) {
    const auto period = static_cast<std::size_t>(p);
    const std::size_t w = std::max(window, 2 * period);
    if (n < w + period) continue;
    bool periodic = true;
    for (std::size_t k = n - w; k < n && periodic; ++k) {
      for (std::size_t c = 0; c < 4; ++c) {
        if (!(std::abs(samples[k][c] - samples[k - period][c]) < threshold)) {
          periodic = false;
          break;
        }
      }
    }
    if (periodic) return p;
  }
  return 0;
}

BatchEstimate batch_mean(const std::vector<double>& series, std::size_t first, int batch_count) {
  BatchEstimate out;
  if (series.size() <= first) return out;
  const std::size_t n = series.size() - first;
  const auto batches = static_cast<std::size_t>(std::max(1, batch_count));
  const std::size_t per_batch = n / batches;
  double total = 0.0;
  for (std::size_t k = first; k < series.size(); ++k) total += series[k];
  out.mean = total / static_cast<double>(n);
  if (per_batch == 0 || batches < 2) return out;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (std::size_t b = 0; b < batches; ++b) {
    double m = 0.0;
    for (std::size_t k = 0; k < per_batch; ++k) m += series[first + b * per_batch + k];
    m /= static_cast<double>(per_batch);
    sum += m;
    sum_sq += m * m;
  }
  const auto nb = static_cast<double>(batches);
  const double mean_of_batches = sum / nb;
  const double variance =
      std::max(0.0, (sum_sq - nb * mean_of_batches * mean_of_batches) / (nb - 1));
  out.standard_error = std::sqrt(variance / nb);
  return out;
}

}  // namespace vibro::twoblock
