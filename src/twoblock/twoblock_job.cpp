#include "twoblock/twoblock_job.hpp"

#include <cmath>
#include <limits>

#include "twoblock/mu_sweep.hpp"

namespace vibro::twoblock {
namespace {

std::vector<double> mu_numbers(const MuResult& r) {
  return {
      r.mu,           r.mu_error,     static_cast<double>(r.orbit_period), r.converged ? 1.0 : 0.0,
      r.dmu_duration, r.dmu_tolerance};
}

}  // namespace

std::vector<double> sweep_frequencies(const TwoBlockConfig& c, double amplitude, double force) {
  if (c.sweep_variable == SweepVariable::kFrequency) return c.sweep_values;
  std::vector<double> f;
  for (double g : c.sweep_values) f.push_back(std::sqrt(g * force / amplitude));
  return f;
}

ResultTable run_mu_sweep(const TwoBlockConfig& c) {
  ResultTable t({"A", "F_P", "f", "Gamma", "mu", "mu_err", "$regime", "orbit_period", "converged",
                 "dmu_duration", "dmu_tolerance", "transient_periods", "measured_periods"});
  for (double a : c.amplitudes) {
    for (double fp : c.forces) {
      TwoBlockParameters p = c.two_block;
      p.amplitude = a;
      p.force_p = fp;
      for (const auto& pt : sweep_mu(p, sweep_frequencies(c, a, fp), c.measure)) {
        std::vector<double> row = {a, fp, pt.frequency, pt.reduced_acceleration};
        for (double v : mu_numbers(pt.result)) row.push_back(v);
        row.push_back(pt.result.transient_periods);
        row.push_back(pt.result.measured_periods);
        t.add_row(row, {regime_name(pt.result)});
      }
    }
  }
  return t;
}

ResultTable run_mu_min(const TwoBlockConfig& c) {
  ResultTable t({"A", "F_P", "f_min", "Gamma_min", "mu_min", "mu_err", "$regime", "orbit_period",
                 "converged", "dmu_duration", "dmu_tolerance", "at_sweep_edge", "refined",
                 "evaluations"});
  for (double fp : c.forces) {
    for (double a : c.amplitudes) {
      TwoBlockParameters p = c.two_block;
      p.amplitude = a;
      p.force_p = fp;
      const MuMinimum m = find_mu_min(p, sweep_frequencies(c, a, fp), c.measure);
      std::vector<double> row = {a, fp, m.best.frequency, m.best.reduced_acceleration};
      for (double v : mu_numbers(m.best.result)) row.push_back(v);
      row.push_back(m.at_sweep_edge ? 1.0 : 0.0);
      row.push_back(m.refined ? 1.0 : 0.0);
      row.push_back(m.evaluations);
      t.add_row(row, {regime_name(m.best.result)});
    }
  }
  return t;
}

ResultTable run_one_particle(const TwoBlockConfig& c) {
  ResultTable t({"A", "gamma0", "alpha", "f", "gamma", "energy", "energy_analytic", "drel_duration",
                 "drel_tolerance"});
  for (double a : c.amplitudes) {
    for (double g0 : c.gamma0_values) {
      for (double f : c.sweep_values) {
        OneParticleParameters p = c.one_particle;
        p.amplitude = a;
        p.gamma0 = g0;
        p.frequency = f;
        const EnergyResult e = measure_one_particle_energy(p, c.energy);
        const double exact = p.beta == 1.0 ? one_particle_energy_analytic(p)
                                           : std::numeric_limits<double>::quiet_NaN();
        t.add_row(
            {a, g0, p.alpha, f, p.gamma(), e.energy, exact, e.drel_duration, e.drel_tolerance});
      }
    }
  }
  return t;
}

}  // namespace vibro::twoblock
