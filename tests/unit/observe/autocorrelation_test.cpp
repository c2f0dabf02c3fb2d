// The C++ port of pymbar's estimators (observe/autocorrelation) against pymbar itself, and the
// coverage of its 2 s.e. intervals on AR(1) series of known mean.
//
// Reference values: tests/unit/observe/data/make_autocorrelation_reference.py ran pymbar 3.1
// (python3-pymbar), lib/stats.py and lib/adaptive_window.py on the series stored in
// data/autocorrelation_series.csv and wrote data/autocorrelation_reference.csv. The port does
// the same floating-point operations in the same order (numpy's summation included), so the
// values agree to round-off; the tolerance kRel = 1e-10 (relative) leaves room for a compiler
// that evaluates an expression differently without hiding a different algorithm (a lag more or
// less in a sum changes g by 1e-4 or more on these series). Start indices must be equal.
#include "observe/autocorrelation.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "unit/observe/reference_data.hpp"

namespace vibro::observe {
namespace {

constexpr double kRel = 1e-10;
const std::vector<std::string> kSeries = {"ar05", "ar09", "ar099", "transient"};
using reference_data::read_reference;
using reference_data::read_series;

class PymbarReference : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    series_ = read_series();
    ref_ = read_reference();
  }
  static void TearDownTestSuite() {
    std::cout << "compared " << compared_.size() << " of the " << ref_.size()
              << " reference values; largest relative difference: " << worst_ << "\n";
  }
  static std::span<const double> part(const std::string& name, const std::string& which) {
    const std::vector<double>& x = series_.at(name);
    return which == "all" ? std::span<const double>(x) : std::span<const double>(x).subspan(500);
  }
  // Relative agreement with the reference value `key` (which must exist).
  static void expect_close(const std::string& key, double got) {
    ASSERT_EQ(ref_.count(key), 1U) << key;
    compared_.insert(key);
    const double want = ref_.at(key);
    const double rel = want == 0.0 ? std::abs(got) : std::abs(got - want) / std::abs(want);
    worst_ = std::max(worst_, rel);
    EXPECT_LE(rel, kRel) << key << ": " << got << " against pymbar's " << want;
  }
  static void expect_index(const std::string& key, std::size_t got) {
    ASSERT_EQ(ref_.count(key), 1U) << key;
    compared_.insert(key);
    EXPECT_EQ(static_cast<double>(got), ref_.at(key)) << key;
  }
  static inline std::map<std::string, std::vector<double>> series_;
  static inline std::map<std::string, double> ref_;
  static inline double worst_ = 0.0;
  static inline std::set<std::string> compared_;
};

TEST_F(PymbarReference, StatisticalInefficiency) {
  for (const std::string& name : kSeries) {
    for (const std::string which : {"all", "tail500"}) {
      const std::string key = name + "." + which;
      expect_close(key + ".g", statistical_inefficiency(part(name, which)).value());
      expect_close(key + ".g_fast", statistical_inefficiency(part(name, which), true).value());
    }
  }
}

TEST_F(PymbarReference, DetectEquilibration) {
  struct Case {
    bool fast;
    std::size_t nskip;
  };
  for (const std::string& name : kSeries) {
    for (const std::string which : {"all", "tail500"}) {
      for (const Case c : {Case{true, 1}, Case{true, 7}, Case{false, 50}}) {
        const std::string key = name + "." + which + ".equilibration.fast" +
                                std::to_string(int(c.fast)) + ".nskip" + std::to_string(c.nskip);
        const Equilibration e = detect_equilibration(part(name, which), c.fast, c.nskip);
        expect_index(key + ".t0", e.t0);
        expect_close(key + ".g", e.g);
        expect_close(key + ".n_eff", e.n_eff_max);
      }
    }
  }
}

TEST_F(PymbarReference, AutocorrelatedMeanWithCoarsening) {
  for (const std::string& name : kSeries) {
    for (const std::size_t max_points : {2000, 500, 190}) {
      const std::string key = name + ".mean.max" + std::to_string(max_points);
      const SeriesMean m = autocorrelated_mean(series_.at(name), max_points);
      expect_close(key + ".mean", m.mean);
      expect_close(key + ".se", m.std_error);
      expect_close(key + ".g", m.g);
      expect_close(key + ".n_eff", m.n_eff);
      expect_index(key + ".t_eq", m.t_eq);
    }
  }
  // The transient is found: its decay (40 exp(-i / 150) on an AR(1) of sd 2.3) is below the
  // noise after about 3 decay times.
  EXPECT_GT(autocorrelated_mean(series_.at("transient")).t_eq, 300U);
}

// lib/adaptive_window.py's apply_rule on two of the series sampled every 0.01 s (the reference
// script's RULE): the same stop, the same transient, the same window's means and errors.
TEST_F(PymbarReference, AdaptiveRuleAsPython) {
  AdaptiveRule rule;
  rule.min_time_s = 2.0;
  rule.check_every_s = 1.0;
  rule.cap_s = 20.0;
  rule.min_n_eff = 20.0;
  rule.max_transient_fraction = 0.5;
  rule.targets = {{"transient", 0.0035}, {"ar09", 0.0035}};
  const double dt = 0.01;
  std::size_t checks = 0;
  AdaptiveDecision d;
  double t_stop = 0.0;
  for (const double t : adaptive_check_times(rule)) {
    std::size_t n = 0;  // samples at i dt <= t (+1e-9 of the spacing), as the Python's
    while (n < 2000 && static_cast<double>(n) * dt <= t + 1e-9 * dt) ++n;
    const std::span<const double> a(series_.at("transient").data(), n);
    const std::span<const double> b(series_.at("ar09").data(), n);
    d = check_adaptive_window(rule, {a, b}, t);
    ++checks;
    t_stop = t;
    if (d.stop) break;
  }
  expect_close("rule.t_stop", t_stop);
  expect_index("rule.at_cap", d.at_cap ? 1 : 0);
  expect_index("rule.t0", d.t0);
  expect_index("rule.checks", checks);
  for (const AdaptiveQuantity& q : d.quantities) {
    expect_close("rule." + q.name + ".mean", q.window.mean);
    expect_close("rule." + q.name + ".se", q.window.std_error);
    expect_close("rule." + q.name + ".rel_err", q.relative_error);
    EXPECT_TRUE(q.reached) << q.name;
  }
}

// Stationary AR(1) series x_t = phi x_{t-1} + e_t, e ~ N(0, 1), the first sample from the
// stationary law: mean 0, variance 1 / (1 - phi^2), g = (1 + phi) / (1 - phi).
double coverage(double phi, std::size_t n, std::size_t max_points, std::uint64_t seed) {
  constexpr int kReplicas = 2000;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<double> x(n);
  int hits = 0;
  for (int r = 0; r < kReplicas; ++r) {
    x[0] = normal(rng) / std::sqrt(1.0 - phi * phi);
    for (std::size_t i = 1; i < n; ++i) x[i] = phi * x[i - 1] + normal(rng);
    const SeriesMean m = autocorrelated_mean(x, max_points, false);
    hits += std::abs(m.mean) < 2.0 * m.std_error ? 1 : 0;
  }
  return static_cast<double>(hits) / kReplicas;
}

// The band of tests/workflow/test_series_errors.py: 2000 replicas give the coverage with a
// binomial sd of 0.47 % at the nominal 95.45 %, so [93 %, 97 %] lies 5.2 sd below and 3.3 sd
// above it. The seeds are fixed, so the outcome is too.
TEST(AutocorrelatedMean, TwoStandardErrorsCoverTheTrueMean) {
  struct Case {
    double phi;
    std::size_t n, max_points;
  };
  std::uint64_t seed = 2024;
  for (const Case c : {Case{0.5, 1000, kMaxAcfPoints}, Case{0.9, 2000, kMaxAcfPoints},
                       Case{0.9, 4000, 1000}, Case{0.99, 40000, 2000}}) {
    const double cov = coverage(c.phi, c.n, c.max_points, ++seed);
    std::cout << "phi " << c.phi << ", N " << c.n << ", max_points " << c.max_points
              << ": coverage " << cov << "\n";
    EXPECT_GE(cov, 0.93) << c.phi << " " << c.n;
    EXPECT_LE(cov, 0.97) << c.phi << " " << c.n;
  }
}

TEST(AutocorrelatedMean, ShortConstantAndNonFiniteSeries) {
  EXPECT_TRUE(std::isnan(autocorrelated_mean(std::vector<double>{}).mean));
  const SeriesMean three = autocorrelated_mean(std::vector<double>{1.0, 2.0, 3.0});
  EXPECT_EQ(three.mean, 2.0);
  EXPECT_TRUE(std::isnan(three.std_error));
  const SeriesMean flat = autocorrelated_mean(std::vector<double>(100, 4.0));
  EXPECT_EQ(flat.mean, 4.0);
  EXPECT_EQ(flat.std_error, 0.0);
  EXPECT_EQ(flat.g, 1.0);
  EXPECT_FALSE(statistical_inefficiency(std::vector<double>(100, 4.0)).has_value());
  EXPECT_FALSE(statistical_inefficiency(std::vector<double>{1.0}).has_value());
  const Equilibration e = detect_equilibration(std::vector<double>(100, 4.0));
  EXPECT_EQ(e.t0, 0U);
  EXPECT_EQ(e.n_eff_max, 1.0);
  // Non-finite samples are left out, as lib/stats.py does.
  std::vector<double> with_nan = {1.0, NAN, 2.0, 3.0, INFINITY, 4.0, 5.0};
  const SeriesMean m = autocorrelated_mean(with_nan);
  EXPECT_EQ(m.mean, 3.0);
  EXPECT_EQ(m.std_error, autocorrelated_mean(std::vector<double>{1, 2, 3, 4, 5}).std_error);
}

TEST(AutocorrelatedMean, NumpySumOrder) {
  // numpy's pairwise order keeps the small terms together where a running sum loses them:
  // np.sum([1.0] + [1e-16] * 15) is 1.0000000000000016, Python's sum() gives 1.0.
  std::vector<double> x(16, 1e-16);
  x[0] = 1.0;
  EXPECT_EQ(numpy_sum(x), 1.0000000000000016);
  EXPECT_EQ(numpy_sum(std::vector<double>{}), 0.0);
  EXPECT_TRUE(std::isnan(numpy_mean(std::vector<double>{})));
  EXPECT_EQ(numpy_std(std::vector<double>{1.0, 3.0}, 1), std::sqrt(2.0));
}

TEST(AdaptiveWindow, CheckTimesAndRuleChecks) {
  AdaptiveRule rule;
  rule.targets = {{"K", 0.05}};
  const std::vector<double> times = adaptive_check_times(rule);
  ASSERT_EQ(times.size(), 45U);  // 2, 3, ..., 45, then the cap 46
  EXPECT_EQ(times.front(), 2.0);
  EXPECT_EQ(times[43], 45.0);
  EXPECT_EQ(times.back(), 46.0);
  rule.cap_s = 10.5;
  EXPECT_EQ(adaptive_check_times(rule).back(), 10.5);
  EXPECT_EQ(adaptive_check_times(rule).size(), 10U);  // 2 ... 10, 10.5
  AdaptiveRule bad = rule;
  bad.check_every_s = 0.0;
  EXPECT_THROW(adaptive_check_times(bad), InputError);
  bad = rule;
  bad.targets.clear();
  EXPECT_THROW(validate_adaptive_rule(bad), InputError);
  bad = rule;
  bad.targets[0].relative_error = -1.0;
  EXPECT_THROW(validate_adaptive_rule(bad), InputError);
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(check_adaptive_window(rule, {x, x}, 3.0), InputError);
}

// A quantity whose mean is zero (a vane that does not turn) never reaches a relative target:
// the run goes on to the cap and says so; one that reaches it stops the run before.
TEST(AdaptiveWindow, ZeroMeanRunsToTheCap) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::vector<double> zero(3000), k(3000);
  for (std::size_t i = 0; i < zero.size(); ++i) {
    zero[i] = (i % 2 == 0 ? 1.0 : -1.0);
    k[i] = 10.0 + normal(rng);
  }
  AdaptiveRule rule;
  rule.cap_s = 30.0;
  rule.targets = {{"K", 0.05}, {"omega_deg_s", 0.10}};
  AdaptiveDecision d = check_adaptive_window(rule, {k, zero}, 10.0);
  EXPECT_FALSE(d.stop);
  EXPECT_TRUE(d.quantities[0].reached);
  EXPECT_FALSE(d.quantities[1].reached);
  EXPECT_TRUE(std::isinf(d.quantities[1].relative_error));
  d = check_adaptive_window(rule, {k, zero}, 30.0);
  EXPECT_TRUE(d.stop);
  EXPECT_TRUE(d.at_cap);
  rule.targets.pop_back();
  d = check_adaptive_window(rule, {k}, 10.0);
  EXPECT_TRUE(d.stop);
  EXPECT_FALSE(d.at_cap);
  // Too few effective samples: not reached, whatever the error.
  rule.min_n_eff = 1e9;
  EXPECT_FALSE(check_adaptive_window(rule, {k}, 10.0).stop);
}

// What one check costs on the longest series a run gives it (50k samples, two quantities, one
// strongly correlated): printed, not asserted (the machine is shared).
TEST(AdaptiveWindow, CostOfOneCheck) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  std::vector<double> a(50000), b(50000);
  a[0] = b[0] = 0.0;
  for (std::size_t i = 1; i < a.size(); ++i) {
    a[i] = 0.99 * a[i - 1] + normal(rng);
    b[i] = 0.9 * b[i - 1] + normal(rng);
  }
  for (double& v : a) v += 100.0;
  for (double& v : b) v += 100.0;
  AdaptiveRule rule;
  rule.targets = {{"K", 0.05}, {"omega_deg_s", 0.10}};
  const auto start = std::chrono::steady_clock::now();
  const AdaptiveDecision d = check_adaptive_window(rule, {a, b}, 30.0);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "one check, 2 x 50000 samples: " << s << " s (t0 " << d.t0 << ")\n";
  EXPECT_TRUE(d.stop);
  // The worst case: a series that drifts, whose autocorrelation never goes negative before the
  // longest lags (pymbar's sum runs over about every lag of the coarsened series).
  std::vector<double> ramp(50000);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = 1.0 + 1e-5 * static_cast<double>(i);
  const auto t1 = std::chrono::steady_clock::now();
  const SeriesMean m = autocorrelated_mean(ramp);
  const double s1 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  std::cout << "a drifting series of 50000 samples: " << s1 << " s (g " << m.g << ")\n";
  EXPECT_GT(m.g, 1000.0);
}

}  // namespace
}  // namespace vibro::observe
