// mu_min over A at several F_P: small A gives mu_min = 1 (the contact never opens); for Hertz
// contacts, how well the curves collapse over A^n / F_P for n = 1, 1.5, 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "twoblock/collapse_metric.hpp"
#include "twoblock/mu_sweep.hpp"

namespace vibro::twoblock {
namespace {

std::vector<double> frequency_grid() {
  // The minimum sits at a resonance dip (f ~ 0.1-0.25 here): a log grid fine enough to see it.
  std::vector<double> f;
  for (int i = 0; i < 20; ++i) f.push_back(0.05 * std::pow(10.0, i / 19.0));
  return f;
}

MeasureSettings settings() {
  MeasureSettings s;
  s.tolerance = 1e-8;         // <mu> to ~1e-7 on periodic points, far below the spreads compared
  s.irregular_periods = 200;  // irregular points: +-0.01, also below the spreads compared
  return s;
}

double mu_min(double beta, double amplitude, double force) {
  TwoBlockParameters p;
  p.beta = beta;
  p.amplitude = amplitude;
  p.force_p = force;
  return find_mu_min(p, frequency_grid(), settings()).best.result.mu;
}

TEST(MuMin, SmallAmplitudeKeepsContact) {
  for (double beta : {1.0, 1.5}) {
    TwoBlockParameters p;
    p.beta = beta;
    p.amplitude = 1e-3;
    p.force_p = 0.1;
    const MuMinimum m = find_mu_min(p, frequency_grid(), settings());
    EXPECT_EQ(m.best.result.regime, Regime::kContact) << "beta " << beta;
    EXPECT_NEAR(m.best.result.mu, 1.0, 1e-12);  // a sum of contact intervals: rounding only
  }
  // ...and a large one does not (the comparison can fail).
  EXPECT_LT(mu_min(1.5, 0.3, 0.1), 0.5);
}

TEST(MuMin, HertzCollapseOverPowersOfA) {
  // The seed reports that Hertz mu_min collapses over A^2 / F_P. We compare three candidate
  // variables A^n / F_P, n = 1, 1.5, 2, on the same runs (A = sqrt(x F_P) for x = A^2 / F_P).
  // n = 1.5 is A / c0^(3/2) with c0 = (F_P / k)^(2/3) the static Hertz compression.
  // Measured with this model (tolerance 1e-8, 200 irregular periods; docs/twoblock.md):
  //   spread over A/F_P 0.105, over A^1.5/F_P 0.057, over A^2/F_P 0.155,
  // i.e. A^2 / F_P does NOT collapse better than A / F_P here; A^1.5 / F_P is clearly best.
  // The assertions encode that measurement with margins of ~3 noise levels (~0.01 each).
  const std::vector<double> forces = {0.1, 0.01};
  const std::vector<double> xs = {0.01, 0.03, 0.1, 0.3, 1.0, 3.0};
  std::vector<Curve> over_a2, over_a15, over_a;
  for (double fp : forces) {
    Curve c2, c15, c1;
    for (double x : xs) {
      const double a = std::sqrt(x * fp);
      const double mu = mu_min(1.5, a, fp);
      std::printf("F_P = %-6g A = %-9.4g A^2/F_P = %-6g A/F_P = %-8.4g mu_min = %.4f\n", fp, a, x,
                  a / fp, mu);
      c2.x.push_back(x);
      c15.x.push_back(std::pow(a, 1.5) / fp);
      c1.x.push_back(a / fp);
      for (Curve* c : {&c2, &c15, &c1}) c->y.push_back(mu);
    }
    over_a2.push_back(c2);
    over_a15.push_back(c15);
    over_a.push_back(c1);
  }
  const double spread_a2 = collapse_spread(over_a2);
  const double spread_a15 = collapse_spread(over_a15);
  const double spread_a = collapse_spread(over_a);
  std::printf("collapse spread: over A/F_P %.4f, over A^1.5/F_P %.4f, over A^2/F_P %.4f\n",
              spread_a, spread_a15, spread_a2);
  EXPECT_LT(spread_a15, spread_a - 0.03);
  EXPECT_LT(spread_a15, spread_a2 - 0.03);
  EXPECT_LT(spread_a15, 0.07);
}

TEST(CollapseMetric, ZeroForIdenticalCurvesAndPositiveOtherwise) {
  const Curve a{{1.0, 2.0, 4.0}, {1.0, 0.5, 0.2}};
  Curve b = a;
  EXPECT_DOUBLE_EQ(collapse_spread({a, b}), 0.0);
  b.y = {1.1, 0.6, 0.3};
  EXPECT_NEAR(collapse_spread({a, b}), 0.1, 1e-12);
  const Curve far{{10.0, 20.0}, {0.0, 0.0}};
  EXPECT_TRUE(std::isinf(collapse_spread({a, far})));
}

}  // namespace
}  // namespace vibro::twoblock
