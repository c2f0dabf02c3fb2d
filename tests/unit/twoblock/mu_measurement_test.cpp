// <mu> at the check point A = 0.037, F_P = 0.0123 (Hooke, k = 1, gamma = 5, l0 = 1), against
// values measured with an independent integrator (quoted in the issue to 3 decimals) and against
// our own scipy DOP853 cross-check (rtol 1e-11, 400001 samples over 40 periods after 300):
// 0.4792 (f = 0.31) and 0.5107 (f = 0.45).
#include "twoblock/mu_measurement.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/errors.hpp"

namespace vibro::twoblock {
namespace {

MuResult at(double f) {
  TwoBlockParameters p;
  p.beta = 1.0;
  p.amplitude = 0.037;
  p.force_p = 0.0123;
  p.frequency = f;
  return measure_mu(p, MeasureSettings{});
}

TEST(CheckPoint, PeriodicPointsAreConvergedAndMatchReferences) {
  struct Case {
    double f, quoted;
  };
  // The quoted values carry 3 decimals; two of them differ from ours by ~8e-4 (0.4792 vs 0.480,
  // 0.5107 vs 0.510), which our scipy check reproduces, so the bound is 1.5e-3.
  for (const Case c : {Case{0.31, 0.480}, Case{0.45, 0.510}, Case{0.6, 0.539}, Case{0.83, 0.581}}) {
    const MuResult r = at(c.f);
    EXPECT_EQ(r.regime, Regime::kPeriodic) << "f = " << c.f;
    EXPECT_TRUE(r.converged) << "f = " << c.f << " dmu_duration " << r.dmu_duration
                             << " dmu_tolerance " << r.dmu_tolerance;
    EXPECT_LT(r.dmu_duration, 1e-4);
    EXPECT_LT(r.dmu_tolerance, 1e-4);
    EXPECT_NEAR(r.mu, c.quoted, 1.5e-3) << "f = " << c.f;
  }
  // scipy cross-check to its sampling resolution (1e-4 from 1e4 samples per period).
  EXPECT_NEAR(at(0.31).mu, 0.4792, 1e-4);
  EXPECT_NEAR(at(0.45).mu, 0.5107, 1e-4);
}

TEST(CheckPoint, LowFrequenciesAreIrregularWithAnUncertainty) {
  // The issue reports <mu> moving by ~0.02 with tolerance or duration at f = 0.12 and 0.2: the
  // code must say so (irregular, not converged) and quote an uncertainty instead.
  for (double f : {0.12, 0.2}) {
    const MuResult r = at(f);
    EXPECT_EQ(r.regime, Regime::kIrregular) << "f = " << f;
    EXPECT_FALSE(r.converged);
    EXPECT_GT(r.mu_error, 1e-4);
    EXPECT_LT(r.mu_error, 0.05);
    printf("f = %.2f: mu = %.4f +- %.4f, dmu_duration %.3g, dmu_tolerance %.3g\n", f, r.mu,
           r.mu_error, r.dmu_duration, r.dmu_tolerance);
  }
}

// Issue 24.3: the work of one case is bounded; beyond the step limit the case is refused, named.
TEST(CheckPoint, StepLimitRefusesTheCaseNamingIt) {
  TwoBlockParameters p;
  p.beta = 1.0;
  p.amplitude = 0.037;
  p.force_p = 0.0123;
  p.frequency = 0.45;
  MeasureSettings s;
  s.max_steps = 1000;
  try {
    measure_mu(p, s);
    ADD_FAILURE() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("A = 0.037, F_P = 0.0123, f = 0.45 needs more than 1000"),
              std::string::npos)
        << e.what();
  }
  EXPECT_LT(at(0.45).steps, MeasureSettings{}.max_steps);  // the default leaves room
}

}  // namespace
}  // namespace vibro::twoblock
