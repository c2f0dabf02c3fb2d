// The seed's small-oscillation analysis of the Hertz case, evaluated against the numerical
// solution of the same reduced equation; prints the table reproduced in docs/twoblock.md.
#include "twoblock/small_oscillation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace vibro::twoblock {
namespace {

std::vector<SmallOscillationCase> cases() {
  std::vector<SmallOscillationCase> out;
  for (double a : {0.002, 0.01}) {
    for (double force : {0.02, 0.1}) {
      for (double w : {2.0, 5.0, 10.0}) out.push_back({a, force, w, 5.0, 1.5});
    }
  }
  return out;
}

TEST(SmallOscillation, TableAgainstNumerics) {
  std::printf(
      "| A' | F'_P | w' | <psi^2> num | seed | inertial | linear | q num | q(seed) |"
      " q(inertial) | q(linear) | q(psi=0) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& c : cases()) {
    const SmallOscillationRow r = evaluate_small_oscillation(c);
    std::printf("| %g | %g | %g | %.4g | %.4g | %.4g | %.4g | %.6g | %.6g | %.6g | %.6g | %.6g |\n",
                c.amplitude, c.force, c.omega, r.psi2_numeric, r.psi2_seed, r.psi2_inertial,
                r.psi2_linear, r.q_numeric, r.q_seed, r.q_inertial, r.q_linear, r.q_static);
    // The linear response is the controlled approximation for small a: its <psi^2> must agree
    // to O(a) relative (the quadratic term shifts the response by ~lambda * |q| + amplitude),
    // and q to within the y^3 terms dropped in the expansion (~F^2 / 10 relative).
    EXPECT_NEAR(r.psi2_numeric / r.psi2_linear, 1.0, 0.05) << c.amplitude << " " << c.omega;
    EXPECT_NEAR(r.q_numeric, r.q_linear, 0.02 * std::abs(r.q_linear) + 1e-6);
    // The seed's printed <psi^2> is not small (it grows like w^2 g^2 / 2 with no amplitude);
    // with g = 5 it predicts no small-oscillation steady state at all.
    EXPECT_GT(r.psi2_seed, 100.0 * r.psi2_numeric);
  }
}

}  // namespace
}  // namespace vibro::twoblock
