// A port of pymbar 3.1's timeseries estimators (statisticalInefficiency, detectEquilibration)
// and of lib/stats.py's autocorrelated_mean; see autocorrelation.hpp for the references and for
// what is mirrored operation by operation.
#include "observe/autocorrelation.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "core/errors.hpp"

namespace vibro::observe {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kPairwiseBlock = 128;  // numpy's PW_BLOCKSIZE
constexpr std::size_t kReduceChunk = 8192;   // numpy's ufunc buffer size (NPY_BUFSIZE)

// numpy's pairwise_sum_DOUBLE (numpy/core/src/umath/loops_utils.h.src).
double pairwise_sum(const double* a, std::size_t n) {
  if (n < 8) {
    double res = 0.0;
    for (std::size_t i = 0; i < n; ++i) res += a[i];
    return res;
  }
  if (n <= kPairwiseBlock) {
    double r[8];
    for (std::size_t j = 0; j < 8; ++j) r[j] = a[j];
    std::size_t i = 8;
    for (; i < n - (n % 8); i += 8) {
      for (std::size_t j = 0; j < 8; ++j) r[j] += a[i + j];
    }
    double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) res += a[i];
    return res;
  }
  std::size_t n2 = n / 2;
  n2 -= n2 % 8;
  return pairwise_sum(a, n2) + pairwise_sum(a + n2, n - n2);
}

// pymbar's lag-t term: sum(dA[0:N-t] * dA[t:N] + dA[0:N-t] * dA[t:N]) / (2 (N - t) sigma2), the
// products formed into `work` as numpy forms its temporary array.
double correlation_at(const std::vector<double>& d, std::size_t t, double sigma2,
                      std::vector<double>& work) {
  const std::size_t n = d.size();
  const std::size_t m = n - t;
  for (std::size_t i = 0; i < m; ++i) {
    const double p = d[i] * d[i + t];
    work[i] = p + p;
  }
  return numpy_sum(std::span<const double>(work.data(), m)) /
         (2.0 * static_cast<double>(m) * sigma2);
}

bool finite_only(std::span<const double> x) {
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

double numpy_sum(std::span<const double> x) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); i += kReduceChunk) {
    s += pairwise_sum(x.data() + i, std::min(kReduceChunk, x.size() - i));
  }
  return s;
}

double numpy_mean(std::span<const double> x) {
  if (x.empty()) return kNan;
  return numpy_sum(x) / static_cast<double>(x.size());
}

double numpy_std(std::span<const double> x, std::size_t ddof) {
  if (x.size() <= ddof) return kNan;
  const double mean = numpy_mean(x);
  std::vector<double> sq(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = x[i] - mean;
    sq[i] = d * d;
  }
  return std::sqrt(numpy_sum(sq) / static_cast<double>(x.size() - ddof));
}

std::optional<double> statistical_inefficiency(std::span<const double> x, bool fast,
                                               std::size_t mintime) {
  const std::size_t n = x.size();
  if (n < 2) return std::nullopt;
  const double mu = numpy_mean(x);
  std::vector<double> d(n), work(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = x[i] - mu;
  for (std::size_t i = 0; i < n; ++i) work[i] = d[i] * d[i];
  const double sigma2 = numpy_sum(work) / static_cast<double>(n);
  if (sigma2 == 0.0) return std::nullopt;
  double g = 1.0;
  std::size_t t = 1, increment = 1;
  while (t < n - 1) {
    const double c = correlation_at(d, t, sigma2, work);
    if (c <= 0.0 && t > mintime) break;
    g += 2.0 * c * (1.0 - static_cast<double>(t) / static_cast<double>(n)) *
         static_cast<double>(increment);
    t += increment;
    if (fast) ++increment;
  }
  return std::max(g, 1.0);
}

Equilibration detect_equilibration(std::span<const double> x, bool fast, std::size_t nskip) {
  const std::size_t n = x.size();
  if (n < 2 || numpy_std(x) == 0.0) return {0, 1.0, 1.0};
  nskip = std::max<std::size_t>(nskip, 1);
  // pymbar's np.ones([T - 1], np.float32) arrays: starts not tried keep 1.
  std::vector<float> g_t(n - 1, 1.0F), n_eff_t(n - 1, 1.0F);
  for (std::size_t t = 0; t < n - 1; t += nskip) {
    const double count = static_cast<double>(n - t + 1);
    const std::optional<double> g = statistical_inefficiency(x.subspan(t), fast);
    g_t[t] = static_cast<float>(g ? *g : count);
    n_eff_t[t] = static_cast<float>(count / static_cast<double>(g_t[t]));
  }
  const std::size_t best =
      static_cast<std::size_t>(std::max_element(n_eff_t.begin(), n_eff_t.end()) - n_eff_t.begin());
  return {best, static_cast<double>(g_t[best]), static_cast<double>(n_eff_t[best])};
}

Coarsened coarsen(std::span<const double> x, std::size_t max_points) {
  Coarsened c;
  max_points = std::max<std::size_t>(max_points, 1);
  c.group = std::max<std::size_t>(1, (x.size() + max_points - 1) / max_points);
  const std::size_t m = x.size() / c.group;
  c.values.resize(m);
  for (std::size_t j = 0; j < m; ++j) {
    c.values[j] = numpy_sum(x.subspan(j * c.group, c.group)) / static_cast<double>(c.group);
  }
  return c;
}

SeriesMean autocorrelated_mean(std::span<const double> x, std::size_t max_points,
                               bool equilibration) {
  std::vector<double> kept;
  if (!finite_only(x)) {
    std::copy_if(x.begin(), x.end(), std::back_inserter(kept),
                 [](double v) { return std::isfinite(v); });
    x = kept;
  }
  const auto n = static_cast<double>(x.size());
  if (x.empty()) return {kNan, kNan, kNan, 0.0, 0};
  const double mean = numpy_mean(x);
  if (x.size() < 4) return {mean, kNan, kNan, n, 0};
  if (numpy_std(x) == 0.0) return {mean, 0.0, 1.0, n, 0};
  const Coarsened c = coarsen(x, max_points);
  const double g = statistical_inefficiency(c.values).value_or(1.0);
  const auto m = static_cast<double>(c.values.size());
  SeriesMean out{mean, numpy_std(c.values, 1) * std::sqrt(g / m), g * static_cast<double>(c.group),
                 m / g, 0};
  if (equilibration) {
    const std::size_t nskip = std::max<std::size_t>(1, c.values.size() / kEquilibrationTrials);
    out.t_eq = detect_equilibration(c.values, true, nskip).t0 * c.group;
  }
  return out;
}

void validate_adaptive_rule(const AdaptiveRule& rule) {
  auto fail = [](const std::string& what, double v, const std::string& expected) {
    throw InputError("adaptive window: " + what + " is " + std::to_string(v) + ", expected " +
                     expected);
  };
  if (!(rule.min_time_s > 0.0)) fail("min_time_s", rule.min_time_s, "> 0");
  if (!(rule.check_every_s > 0.0)) fail("check_every_s", rule.check_every_s, "> 0");
  if (!(rule.cap_s >= rule.min_time_s)) fail("cap_s", rule.cap_s, ">= min_time_s");
  if (!(rule.min_n_eff >= 0.0)) fail("min_n_eff", rule.min_n_eff, ">= 0");
  if (!(rule.max_transient_fraction >= 0.0 && rule.max_transient_fraction <= 1.0)) {
    fail("max_transient_fraction", rule.max_transient_fraction, "in [0, 1]");
  }
  if (rule.targets.empty()) throw InputError("adaptive window: no target, expected one or more");
  for (const AdaptiveTarget& t : rule.targets) {
    if (!(t.relative_error > 0.0)) fail("target " + t.name, t.relative_error, "> 0");
  }
}

std::vector<double> adaptive_check_times(const AdaptiveRule& rule) {
  validate_adaptive_rule(rule);
  const double eps = 1e-9 * rule.check_every_s;
  std::vector<double> times;
  for (std::size_t j = 0;; ++j) {
    const double t = rule.min_time_s + static_cast<double>(j) * rule.check_every_s;
    if (t >= rule.cap_s - eps) break;
    times.push_back(t);
  }
  times.push_back(rule.cap_s);
  return times;
}

AdaptiveDecision check_adaptive_window(const AdaptiveRule& rule,
                                       const std::vector<std::span<const double>>& series,
                                       double now_s) {
  validate_adaptive_rule(rule);
  if (series.size() != rule.targets.size()) {
    throw InputError("adaptive window: " + std::to_string(series.size()) + " series for " +
                     std::to_string(rule.targets.size()) + " targets");
  }
  AdaptiveDecision d;
  d.quantities.resize(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) {
    d.quantities[i].name = rule.targets[i].name;
    d.quantities[i].t_eq = autocorrelated_mean(series[i]).t_eq;
    d.t0 = std::max(d.t0, d.quantities[i].t_eq);
  }
  bool all = true;
  for (std::size_t i = 0; i < series.size(); ++i) {
    AdaptiveQuantity& q = d.quantities[i];
    const std::span<const double> s = series[i];
    const std::size_t cut = std::min(d.t0, s.size());
    q.window = autocorrelated_mean(s.subspan(cut), kMaxAcfPoints, false);
    const double rel = std::abs(q.window.std_error / q.window.mean);
    q.relative_error = std::isfinite(rel) ? rel : kInf;
    const bool steady =
        static_cast<double>(cut) <= rule.max_transient_fraction * static_cast<double>(s.size());
    q.reached = q.relative_error <= rule.targets[i].relative_error &&
                q.window.n_eff >= rule.min_n_eff && steady;
    all = all && q.reached;
  }
  const bool cap = now_s >= rule.cap_s - 1e-9 * rule.check_every_s;
  d.stop = all || cap;
  d.at_cap = cap && !all;
  return d;
}

}  // namespace vibro::observe
