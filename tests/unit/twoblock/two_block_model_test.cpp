// The two spring laws of the two-block model: the compression law F = k c^beta (docs/model.md,
// Two-block model) and the seed appendix-C length law F = k (l0^beta - d^beta), d = l0 - c.
#include "twoblock/two_block_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vibro::twoblock {
namespace {

TEST(SpringLaw, LengthLawMatchesItsDefinitionAndTheSeedExpansion) {
  const double k = 1.3, l0 = 0.8;
  for (double c : {1e-6, 1e-3, 0.1, 0.5}) {
    const double exact = k * (std::pow(l0, 1.5) - std::pow(l0 - c, 1.5));
    // The direct difference loses ~1e-16 absolute to cancellation; the law itself does not.
    EXPECT_NEAR(length_spring_force(k, -c, 1.5, l0), exact, 1e-15) << c;
  }
  // Beyond d = 0 (c > l0) the seed's sign(d) makes it k (l0^beta + |d|^beta).
  EXPECT_NEAR(length_spring_force(k, -1.2 * l0, 1.5, l0),
              k * (std::pow(l0, 1.5) + std::pow(0.2 * l0, 1.5)), 1e-14);
  // Small compressions: k l0^beta (beta y - (3/8) y^2 - y^3 / 16), y = c / l0 (the seed's beta
  // and lambda); the quadratic term is 2.5e-4 of the force here, the rest ~1e-11.
  const double y = 1e-3;
  const double series = k * std::pow(l0, 1.5) * (1.5 * y - 0.375 * y * y - y * y * y / 16.0);
  EXPECT_NEAR(length_spring_force(k, -y * l0, 1.5, l0), series, 1e-10 * series);
  EXPECT_EQ(length_spring_force(k, 1e-3, 1.5, l0), 0.0);  // one-sided
  EXPECT_EQ(length_spring_force(k, -0.2, 1.0, l0), spring_force(k, -0.2, 1.0));
}

TEST(SpringLaw, RestStateCarriesFPUnderBothLaws) {
  for (SpringLaw law : {SpringLaw::kCompression, SpringLaw::kLength}) {
    for (double fp : {1e-3, 0.1, 2.0}) {  // 2.0 > k l0^beta: the length law's d < 0 branch
      TwoBlockParameters p;
      p.law = law;
      p.force_p = fp;
      p.amplitude = 0.01;
      const TwoBlockState s = two_block_rest_state(p);
      TwoBlockState ds{};
      const TwoBlockSystem system(p);
      system(s, ds, 0.0);
      EXPECT_NEAR(ds[kParticleV], 0.0, 1e-13 * fp);
      EXPECT_NEAR(ds[kTopV], 0.0, 1e-13 * fp);
    }
  }
}

}  // namespace
}  // namespace vibro::twoblock
