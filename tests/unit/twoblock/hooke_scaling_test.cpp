// Hooke contacts: the equations are homogeneous of degree one in (positions, A, F_P), so <mu>
// must be the same at (A, F_P) and (s A, s F_P). The integrator's absolute tolerance scales with
// the length scale, so for periodic motion the two runs take the same steps (up to rounding).
#include <gtest/gtest.h>

#include <cmath>

#include "twoblock/mu_measurement.hpp"

namespace vibro::twoblock {
namespace {

TwoBlockParameters hooke(double amplitude, double force, double frequency) {
  TwoBlockParameters p;
  p.beta = 1.0;
  p.amplitude = amplitude;
  p.force_p = force;
  p.frequency = frequency;
  return p;
}

MeasureSettings quick() {
  MeasureSettings s;
  s.check_convergence = false;
  return s;
}

// The return map of a periodic run jitters by ~100 x tolerance from period to period (the step
// sequence differs slightly each period). Two scaled runs whose rounding differs (s not a power
// of two) sample that jitter at different places, so the comparison to 1e-8 needs the jitter in
// <mu> well below 1e-8: tolerance 1e-11.
MeasureSettings precise() {
  MeasureSettings s = quick();
  s.tolerance = 1e-11;
  return s;
}

TEST(HookeScaling, PeriodicMuIsInvariantToTightTolerance) {
  // 1e-8: the exact invariance leaves only rounding and jitter differences (~1e-10 at this
  // tolerance); anything above 1e-8 means a scale-dependent choice crept into the integration
  // (an unscaled tolerance, time step or threshold).
  for (double f : {0.45, 0.83}) {
    const MuResult base = measure_mu(hooke(0.037, 0.0123, f), precise());
    ASSERT_EQ(base.regime, Regime::kPeriodic) << "f = " << f;
    for (double s : {0.1, 0.5, 3.0, 20.0}) {
      const MuResult scaled = measure_mu(hooke(s * 0.037, s * 0.0123, f), precise());
      EXPECT_EQ(scaled.regime, Regime::kPeriodic);
      EXPECT_NEAR(scaled.mu, base.mu, 1e-8) << "f = " << f << ", s = " << s;
    }
  }
}

TEST(HookeScaling, IrregularMuAgreesWithinStatisticalError) {
  // f = 0.2 is irregular (chaotic bouncing of the top plate): rounding differences grow, and the
  // two runs are independent samples of the same attractor. 4 combined standard errors.
  const MuResult base = measure_mu(hooke(0.037, 0.0123, 0.2), quick());
  ASSERT_EQ(base.regime, Regime::kIrregular);
  ASSERT_GT(base.mu_error, 0.0);
  for (double s : {0.5, 3.0}) {
    const MuResult scaled = measure_mu(hooke(s * 0.037, s * 0.0123, 0.2), quick());
    const double sigma = std::hypot(base.mu_error, scaled.mu_error);
    EXPECT_NEAR(scaled.mu, base.mu, 4.0 * sigma) << "s = " << s;
  }
}

TEST(HookeScaling, ComparatorDetectsABrokenScaling) {
  // The invariance needs F_P scaled with A: scaling A alone must change <mu> far beyond 1e-8.
  const MuResult base = measure_mu(hooke(0.037, 0.0123, 0.45), quick());
  const MuResult broken = measure_mu(hooke(3.0 * 0.037, 0.0123, 0.45), quick());
  EXPECT_GT(std::abs(broken.mu - base.mu), 1e-3);
}

}  // namespace
}  // namespace vibro::twoblock
