#include "twoblock/collapse_metric.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vibro::twoblock {
namespace {

double interpolate_log_x(const Curve& c, double log_x) {
  for (std::size_t i = 1; i < c.x.size(); ++i) {
    const double a = std::log(c.x[i - 1]), b = std::log(c.x[i]);
    if (log_x <= b || i + 1 == c.x.size()) {
      const double u = b > a ? (log_x - a) / (b - a) : 0.0;
      return c.y[i - 1] + u * (c.y[i] - c.y[i - 1]);
    }
  }
  return c.y.back();
}

}  // namespace

double collapse_spread(const std::vector<Curve>& curves, int grid_points, double x_min) {
  const double inf = std::numeric_limits<double>::infinity();
  if (curves.size() < 2) return 0.0;
  double lo = -inf, hi = inf;
  for (const auto& c : curves) {
    if (c.x.size() < 2) return inf;
    lo = std::max(lo, std::log(c.x.front()));
    hi = std::min(hi, std::log(c.x.back()));
  }
  if (x_min > 0.0) lo = std::max(lo, std::log(x_min));
  if (!(hi > lo)) return inf;
  double total = 0.0;
  for (int k = 0; k < grid_points; ++k) {
    const double u = lo + (hi - lo) * k / (grid_points - 1);
    double y_min = inf, y_max = -inf;
    for (const auto& c : curves) {
      const double y = interpolate_log_x(c, u);
      y_min = std::min(y_min, y);
      y_max = std::max(y_max, y);
    }
    total += y_max - y_min;
  }
  return total / grid_points;
}

double first_x_below(const Curve& c, double level) {
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    if (c.y[i] < level) return c.x[i];
  }
  return std::numeric_limits<double>::infinity();
}

double log_x_crossing(const Curve& c, double level) {
  for (std::size_t i = 1; i < c.x.size(); ++i) {
    if (c.y[i] < level && level <= c.y[i - 1]) {
      const double a = std::log(c.x[i - 1]), b = std::log(c.x[i]);
      return a + (c.y[i - 1] - level) / (c.y[i - 1] - c.y[i]) * (b - a);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace vibro::twoblock
