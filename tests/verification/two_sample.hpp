#pragma once
// Two-sample comparison used by the statistical cross-checks against LAMMPS: sample mean,
// unbiased variance, and the standard error of the difference of two means from the pooled
// variance, se = s_p sqrt(1/n1 + 1/n2).
#include <cmath>
#include <vector>

namespace vibro::testing {

inline double sample_mean(const std::vector<double>& x) {
  double s = 0;
  for (double y : x) s += y;
  return s / static_cast<double>(x.size());
}

inline double sample_variance(const std::vector<double>& x) {
  const double m = sample_mean(x);
  double s = 0;
  for (double y : x) s += (y - m) * (y - m);
  return s / static_cast<double>(x.size() - 1);
}

inline double pooled_standard_error(const std::vector<double>& a, const std::vector<double>& b) {
  const double n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size());
  const double pooled =
      std::sqrt(((n1 - 1) * sample_variance(a) + (n2 - 1) * sample_variance(b)) / (n1 + n2 - 2));
  return pooled * std::sqrt(1 / n1 + 1 / n2);
}

}  // namespace vibro::testing
