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

// Returns +infinity when the curves share no x range. x_min (> 0), when given, raises the lower
// end of the common range (e.g. to where every curve has left a plateau).
double collapse_spread(const std::vector<Curve>& curves, int grid_points = 50, double x_min = 0.0);

// x of the first sample with y < level; +infinity when there is none.
double first_x_below(const Curve& c, double level);

// log x at which y first drops through level, interpolated linearly in log x between the two
// samples around it; NaN when y never drops through level.
double log_x_crossing(const Curve& c, double level);

}  // namespace vibro::twoblock
