// Hooke contacts with a large F_P: the contacts never open and the model is the linear two-mass
// oscillator. Its steady state is the static compression under F_P plus the harmonic response
//   [k1 + k2 - m w^2 + i w gamma, -k2; -k2, k2 - m w^2] (X, X_t) = ((k1 + i w gamma) A, 0).
#include "twoblock/event_locating_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "twoblock/mu_measurement.hpp"

namespace vibro::twoblock {
namespace {

using cd = std::complex<double>;

TEST(HookeContact, SteadyStateEqualsLinearOscillator) {
  TwoBlockParameters p;
  p.beta = 1.0;
  p.k1 = 1.3;
  p.k2 = 0.8;
  p.gamma = 5.0;
  p.amplitude = 0.01;
  p.force_p = 0.5;
  p.frequency = 0.3;
  const double w = p.angular_frequency();
  const cd a11(p.k1 + p.k2 - p.mass * w * w, w * p.gamma), a12(-p.k2), a22(p.k2 - p.mass * w * w);
  const cd rhs = cd(p.k1, w * p.gamma) * p.amplitude;
  const cd det = a11 * a22 - a12 * a12;
  const cd x_amp = rhs * a22 / det, xt_amp = -a12 * rhs / det;
  const double x_static = -p.force_p / p.k1, xt_static = x_static - p.force_p / p.k2;

  const double tol = 1e-10;
  const double length = two_block_length_scale(p);
  EventLocatingIntegrator<TwoBlockSystem, TwoBlockState> integrator(TwoBlockSystem(p), tol * length,
                                                                    tol, 0.025 / p.frequency);
  integrator.reset(two_block_rest_state(p), 0.0);
  integrator.advance_to(300.0 / p.frequency);  // slowest decay rate ~0.1: e^-100
  double max_error = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const double t = (300.0 + k / 100.0) / p.frequency;
    const double closed = integrator.advance_to(t);
    EXPECT_NEAR(closed, 0.01 / p.frequency, 1e-12);  // always in contact
    const TwoBlockState s = integrator.state();
    const cd phase = std::exp(cd(0.0, w * t));
    max_error = std::max(max_error, std::abs(s[kParticleX] - (x_static + (x_amp * phase).real())));
    max_error = std::max(max_error, std::abs(s[kTopX] - (xt_static + (xt_amp * phase).real())));
  }
  // The global error of a 1e-10 tolerance run over ~1000 time units, relative to the length
  // scale (~0.6): 1e-8 leaves a factor ~100 for error accumulation.
  EXPECT_LT(max_error, 1e-8 * length) << "max error " << max_error;
  // A wrong analytic amplitude (5% off) would show up at ~1e-4: the comparison has teeth.
  EXPECT_GT(0.05 * std::abs(xt_amp), 1e3 * 1e-8 * length);

  const MuResult r = measure_mu(p, MeasureSettings{});
  EXPECT_EQ(r.regime, Regime::kContact);
  EXPECT_DOUBLE_EQ(r.mu, 1.0);
}

}  // namespace
}  // namespace vibro::twoblock
