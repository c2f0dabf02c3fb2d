#pragma once
// Running mean of a sampled series and the standard error of the mean from block averages
// (blocks of equal sample count; 16 blocks or fewer), which stays honest for correlated samples
// as long as blocks are longer than the correlation time.
#include <cmath>
#include <utility>
#include <vector>

namespace vibro::observe {

class TimeAverage {
 public:
  TimeAverage() = default;
  // From the samples of an earlier part of the run (a checkpoint): the same sums follow.
  explicit TimeAverage(std::vector<double> samples) : samples_(std::move(samples)) {}
  void add(double v) { samples_.push_back(v); }
  const std::vector<double>& samples() const { return samples_; }
  std::size_t count() const { return samples_.size(); }
  double mean() const {
    if (samples_.empty()) return std::nan("");
    double s = 0.0;
    for (double v : samples_) s += v;
    return s / static_cast<double>(samples_.size());
  }
  double standard_error(std::size_t blocks = 16) const {
    const std::size_t n = samples_.size();
    if (n < 2 * blocks) blocks = n / 2;
    if (blocks < 2) return std::nan("");
    const std::size_t len = n / blocks;
    std::vector<double> means(blocks, 0.0);
    for (std::size_t b = 0; b < blocks; ++b) {
      for (std::size_t k = 0; k < len; ++k) means[b] += samples_[b * len + k];
      means[b] /= static_cast<double>(len);
    }
    double m = 0.0;
    for (double v : means) m += v;
    m /= static_cast<double>(blocks);
    double var = 0.0;
    for (double v : means) var += (v - m) * (v - m);
    var /= static_cast<double>(blocks - 1);
    return std::sqrt(var / static_cast<double>(blocks));
  }

 private:
  std::vector<double> samples_;
};

// The means of a window's two halves and their difference over its standard error,
//   sigma = (m2 - m1) / sqrt(se1^2 + se2^2)
// (each half's block standard error): a series in steady state gives |sigma| of order 1, one that
// drifts (a vane still spinning up, a bed still compacting) far more. NaN with fewer than 8
// samples.
struct HalvesDrift {
  double first_mean = std::nan(""), second_mean = std::nan(""), sigma = std::nan("");
};

inline HalvesDrift halves_drift(const std::vector<double>& samples) {
  HalvesDrift d;
  const std::size_t half = samples.size() / 2;
  if (half < 4) return d;
  const TimeAverage a(std::vector<double>(samples.begin(), samples.begin() + half));
  const TimeAverage b(std::vector<double>(samples.end() - half, samples.end()));
  d.first_mean = a.mean();
  d.second_mean = b.mean();
  d.sigma = (d.second_mean - d.first_mean) / std::hypot(a.standard_error(), b.standard_error());
  return d;
}

}  // namespace vibro::observe
