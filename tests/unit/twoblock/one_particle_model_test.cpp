// The one-particle model: the integrated kinetic energy equals the linear-response formula, and
// with gamma = gamma0 f^0.67 the energy has an interior maximum in f that moves to lower f as
// gamma0 grows.
#include "twoblock/one_particle_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace vibro::twoblock {
namespace {

OneParticleParameters particle(double gamma0, double f) {
  OneParticleParameters p;
  p.gamma0 = gamma0;
  p.frequency = f;
  p.amplitude = 0.01;
  return p;
}

TEST(OneParticle, NumericEnergyEqualsAnalytic) {
  // Relative 1e-6: the tolerance is 1e-9 and the average is over 80 whole periods, so what is left
  // is the integration error (~1e-8 relative); 1e-6 leaves room and still catches any O(1e-3)
  // mistake in the formula (a wrong factor, the wrong damping frame).
  for (double g0 : {0.5, 5.0}) {
    for (double f : {0.05, 0.16, 0.5, 2.0}) {
      const auto p = particle(g0, f);
      const EnergyResult e = measure_one_particle_energy(p, EnergySettings{});
      EXPECT_NEAR(e.energy / one_particle_energy_analytic(p), 1.0, 1e-6)
          << "g0 " << g0 << " f " << f;
      EXPECT_LT(e.drel_duration, 1e-6);
      EXPECT_LT(e.drel_tolerance, 1e-6);
    }
  }
}

// Frequency of the energy maximum on a log grid, from the integrated energies.
double peak_frequency(double gamma0, std::vector<double>* energies) {
  double best_f = 0.0, best_e = -1.0;
  for (int i = 0; i <= 24; ++i) {
    const double f = 0.01 * std::pow(300.0, i / 24.0);
    EnergySettings s;
    s.check_convergence = false;
    const double e = measure_one_particle_energy(particle(gamma0, f), s).energy;
    energies->push_back(e);
    if (e > best_e) {
      best_e = e;
      best_f = f;
    }
  }
  return best_f;
}

TEST(OneParticle, EnergyHasInteriorMaximumShiftingDownWithDamping) {
  double previous_peak = 1e9;
  for (double g0 : {1.0, 4.0, 16.0}) {
    std::vector<double> e;
    const double f_peak = peak_frequency(g0, &e);
    // Interior: clearly above both ends of the grid (0.01 and 3).
    EXPECT_GT(f_peak, 0.011) << "gamma0 " << g0;
    EXPECT_LT(f_peak, 2.9) << "gamma0 " << g0;
    const double e_max = *std::max_element(e.begin(), e.end());
    EXPECT_GT(e_max, 2.0 * e.front());
    EXPECT_GT(e_max, 2.0 * e.back());
    EXPECT_LT(f_peak, previous_peak) << "gamma0 " << g0;
    printf("gamma0 = %5.1f: energy peak at f = %.4f (E = %.4g)\n", g0, f_peak, e_max);
    previous_peak = f_peak;
  }
}

}  // namespace
}  // namespace vibro::twoblock
