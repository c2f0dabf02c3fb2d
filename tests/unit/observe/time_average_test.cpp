// The window's halves (halves_drift): a steady series gives |sigma| of order 1, a ramp far more.
#include "observe/time_average.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace vibro::observe {

TEST(HalvesDrift, SteadySeriesIsSmallRampIsLarge) {
  std::vector<double> steady, ramp;
  for (int i = 0; i < 64; ++i) {
    steady.push_back(10.0 + ((i * 37) % 11 - 5) * 0.1);
    ramp.push_back(1.0 + 0.5 * i);
  }
  EXPECT_LT(std::abs(halves_drift(steady).sigma), 3.0);
  const HalvesDrift d = halves_drift(ramp);
  EXPECT_GT(d.sigma, 5.0);
  EXPECT_GT(d.second_mean, 2.0 * d.first_mean);
  EXPECT_TRUE(std::isnan(halves_drift({1.0, 2.0, 3.0}).sigma));
}

}  // namespace vibro::observe
