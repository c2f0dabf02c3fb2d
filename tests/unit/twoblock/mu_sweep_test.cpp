// mu_min over A at several F_P: small A gives mu_min = 1 (the contact never opens); for Hertz
// contacts, in the seed's Figure 8 setting, how well the curves collapse over A^n / F_P.
#include "twoblock/mu_sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "twoblock/collapse_metric.hpp"
#include "twoblock/result_table.hpp"
#include "twoblock/twoblock_config.hpp"
#include "twoblock/twoblock_job.hpp"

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

// The seed's Figure 8 setting (F_P = 0.1 and 0.001; workflow/config/twoblock/fig8_*.yaml, the
// same files the CLI and the benchmark run). One curve per F_P; x = A^n / F_P.
std::vector<Curve> curves_over(const ResultTable& t, double n) {
  const auto& a = t.column("A").numbers;
  const auto& fp = t.column("F_P").numbers;
  const auto& mu = t.column("mu_min").numbers;
  std::vector<Curve> out;
  std::vector<double> forces;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    std::size_t k = 0;
    while (k < forces.size() && forces[k] != fp[i]) ++k;
    if (k == forces.size()) {
      forces.push_back(fp[i]);
      out.emplace_back();
    }
    out[k].x.push_back(std::pow(a[i], n) / fp[i]);  // rows come in increasing A per F_P
    out[k].y.push_back(mu[i]);
  }
  return out;
}

// Lower end of the decreasing branch: the largest x at which a curve first drops below 0.99.
double branch_start(const std::vector<Curve>& curves) {
  double x = 0.0;
  for (const auto& c : curves) x = std::max(x, first_x_below(c, 0.99));
  return x;
}

// Effective exponent n from the horizontal offset of the two curves at a fixed mu: they collapse
// over A^n / F_P when n log(A_1 / A_2) = log(F_P1 / F_P2) at every level.
double effective_exponent(const ResultTable& t, double level) {
  const auto curves = curves_over(t, 1.0);  // x = A / F_P; undo the F_P to get log A
  const auto& fp = t.column("F_P").numbers;
  const double f1 = fp.front(), f2 = fp.back();
  const double log_a1 = log_x_crossing(curves.front(), level) + std::log(f1);
  const double log_a2 = log_x_crossing(curves.back(), level) + std::log(f2);
  return std::log(f1 / f2) / (log_a1 - log_a2);
}

ResultTable fig8(const std::string& name) {
  const auto config = load_twoblock_config(std::string(VIBRO_SOURCE_DIR) +
                                           "/workflow/config/twoblock/fig8_" + name + ".yaml");
  EXPECT_EQ(config.forces, (std::vector<double>{0.1, 0.001}));  // the seed's two F_P
  return run_mu_min(config);
}

TEST(MuMin, HertzCollapseInTheSeedSetting) {
  // Compression law F = k c^1.5 (docs/model.md, Two-block model), F_P = 0.1 and 0.001, A = 1e-4
  // ... 1. Measured (docs/twoblock.md, "Collapse variable"); mean spread of the interpolated
  // curves:
  //                 whole overlap   decreasing branch
  //   A / F_P           0.215            0.290
  //   A^1.5 / F_P       0.065            0.053
  //   A^2 / F_P         0.159            0.164
  // and the effective exponent n (curves offset at fixed mu) 1.17, 1.36, 1.44, 1.37, 1.30, 1.27
  // at mu = 0.9, 0.7, 0.5, 0.3, 0.2, 0.1. So A^2 / F_P collapses measurably better than A / F_P
  // (the requirement), but it is not the collapse variable: A^1.5 / F_P is better still,
  // and the data sit between n = 1 and n = 2. Noise on an irregular mu_min is ~0.01-0.02, so the
  // margins below are several noise levels; each assertion fails if the model or the
  // measurement changes the ordering.
  const ResultTable t = fig8("hertz");
  double spread[3], whole[3];
  const double powers[3] = {1.0, 1.5, 2.0};
  for (int i = 0; i < 3; ++i) {
    const auto curves = curves_over(t, powers[i]);
    whole[i] = collapse_spread(curves);
    spread[i] = collapse_spread(curves, 50, branch_start(curves));
    std::printf("A^%.1f/F_P: spread %.4f (whole overlap), %.4f (decreasing branch)\n", powers[i],
                whole[i], spread[i]);
  }
  EXPECT_LT(spread[2], spread[0] - 0.05);  // A^2 beats A   (0.164 < 0.290)
  EXPECT_LT(whole[2], whole[0] - 0.03);    //               (0.159 < 0.215)
  EXPECT_LT(spread[1], spread[2] - 0.05);  // A^1.5 beats A^2 (0.053 < 0.164)
  EXPECT_LT(spread[1], 0.09);
  for (double level : {0.9, 0.7, 0.5, 0.3, 0.2, 0.1}) {
    const double n = effective_exponent(t, level);
    std::printf("effective exponent at mu = %.2f: %.3f\n", level, n);
    EXPECT_GT(n, 1.1) << "mu = " << level;
    EXPECT_LT(n, 1.6) << "mu = " << level;
  }
}

TEST(MuMin, LengthLawHertzCollapsesOverAOverFP) {
  // The spring law of seed appendix C, F = k (l0^1.5 - d^1.5), with l0 = 1: its stiffness at
  // touching is 1.5 k l0^0.5 and the compressions here are << l0, so it is nearly Hookean and
  // mu_min collapses over A / F_P. Near the onset (A / F_P = 0.18, 0.32, 0.56) we measured
  // mu_min = 0.838, 0.567, 0.447 (F_P = 0.1) and 0.832, 0.561, 0.438 (F_P = 0.001): effective
  // exponent 1.00 at mu = 0.7 and 0.5 (the full curves: 0.94 to 1.00; docs/twoblock.md).
  auto config = load_twoblock_config(std::string(VIBRO_SOURCE_DIR) +
                                     "/workflow/config/twoblock/fig8_hertz_length.yaml");
  ASSERT_EQ(config.two_block.law, SpringLaw::kLength);
  config.amplitudes.clear();
  const std::vector<double> ratios = {0.1778279410038923, 0.316227766016838, 0.5623413251903491};
  ResultTable t({"A", "F_P", "mu_min"});
  for (double fp : {0.1, 0.001}) {
    for (double r : ratios) {
      TwoBlockParameters p = config.two_block;
      p.amplitude = r * fp;
      p.force_p = fp;
      const double mu = find_mu_min(p, config.sweep_values, config.measure).best.result.mu;
      std::printf("length law: F_P = %g, A / F_P = %.3f, mu_min = %.4f\n", fp, r, mu);
      t.add_row({p.amplitude, fp, mu}, {});
    }
  }
  for (double level : {0.7, 0.5}) {
    const double n = effective_exponent(t, level);
    EXPECT_NEAR(n, 1.0, 0.08) << "mu = " << level;
  }
  EXPECT_LT(collapse_spread(curves_over(t, 1.0)), 0.03);
  EXPECT_GT(collapse_spread(curves_over(t, 2.0)), 0.15);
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
