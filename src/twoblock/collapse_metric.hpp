#pragma once
// How well several curves y(x) collapse onto one: each curve is interpolated linearly in log x
// on a common grid spanning the x range all curves share, and the metric is the mean, over that
// grid, of the spread max_c y_c - min_c y_c. Zero is a perfect collapse.
#include <vector>

namespace vibro::twoblock {

struct Curve {
  std::vector<double> x;  // > 0, increasing
  std::vector<double> y;
};

// Returns +infinity when the curves share no x range.
double collapse_spread(const std::vector<Curve>& curves, int grid_points = 50);

}  // namespace vibro::twoblock
