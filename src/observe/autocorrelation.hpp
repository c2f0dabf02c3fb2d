#pragma once
// The error of the mean of a correlated series from its autocorrelation, and the detection of
// its transient: what the adaptive measuring window needs in the run loop (docs/statistics.md,
// "Adaptive windows"). The workflow computes the same numbers with pymbar
// (workflow/scripts/lib/stats.py); there is no C++ library for them here, so this is a
// hand-written port of pymbar 3.1's timeseries module (Debian 12's python3-pymbar;
// /usr/lib/python3/dist-packages/pymbar/timeseries.py), of its direct (fft=False) estimator:
//
//   statistical_inefficiency  pymbar.timeseries.statisticalInefficiency(A_n, fast, mintime)
//                             [pymbar 4: statistical_inefficiency]
//   detect_equilibration      pymbar.timeseries.detectEquilibration(A_t, fast, nskip)
//                             [pymbar 4: detect_equilibration]
//   autocorrelated_mean       lib/stats.py autocorrelated_mean (coarsening, s.e., t_eq)
//
// The definitions are those of J. D. Chodera et al., JCTC 3, 26 (2007) (the statistical
// inefficiency g = 1 + 2 sum_t (1 - t/N) C(t), C summed until it first goes non-positive) and
// J. D. Chodera, JCTC 12, 1799 (2016) (the equilibration time t0 that maximises the number of
// effective samples N_eff = (N - t0) / g(t0)). The arithmetic follows pymbar's operation by
// operation, with numpy's summation order (numpy_sum) and, in detect_equilibration, numpy's
// float32 arrays of g and N_eff, so that the results agree with pymbar's to round-off
// (tests/unit/observe/autocorrelation_test.cpp compares them with stored pymbar values).
//
// Cost: statistical_inefficiency makes one pass over the series per lag, up to the first
// non-positive C(t): N times the number of lags (the correlation time, a few times over, for
// a stationary series; up to N for one that drifts). autocorrelated_mean therefore first
// averages groups of k consecutive samples down to at most max_points (kMaxAcfPoints = 20000,
// lib/stats.py's MAX_ACF_POINTS) and tries kEquilibrationTrials start points, so one call on a
// series of any length costs at most about max_points^2 / 2 multiply-adds (2e8 for a series
// that never decorrelates, ~1e7 for the runs' K series), and can be called every check of a run
// on the whole series observed so far (a std::vector<double> that the run appends to).
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace vibro::observe {

// lib/stats.py's MAX_ACF_POINTS and EQUILIBRATION_TRIALS.
inline constexpr std::size_t kMaxAcfPoints = 20000;
inline constexpr std::size_t kEquilibrationTrials = 25;

// numpy's np.sum of a contiguous float64 array, bit for bit: pairwise summation (8 accumulators,
// blocks of 128) over consecutive chunks of 8192 elements, the chunks' sums added in order.
double numpy_sum(std::span<const double> x);
// x.mean() and x.std(ddof) as numpy computes them (NaN for an empty series or n <= ddof).
double numpy_mean(std::span<const double> x);
double numpy_std(std::span<const double> x, std::size_t ddof = 0);

// pymbar's statisticalInefficiency of one series (its autocorrelation): g >= 1. C(t) is
// accumulated at t = 1, 2, 3, ... (fast: t = 1, 2, 4, 7, 11, ..., each weighted by its
// increment) while t < N - 1, and the sum stops at the first C(t) <= 0 with t > mintime.
// std::nullopt where pymbar raises ParameterError: a zero sample variance (a constant series),
// or fewer than 2 samples.
std::optional<double> statistical_inefficiency(std::span<const double> x, bool fast = false,
                                               std::size_t mintime = 3);

// pymbar's detectEquilibration: over the start points t = 0, nskip, 2 nskip, ... < N - 1, the
// one that maximises N_eff(t) = (N - t + 1) / g(t) (pymbar's count, one more than N - t); g and
// N_eff are float32 as pymbar stores them, ties go to the earliest t, and a start where g cannot
// be computed (a constant tail) gets g = N - t + 1. A constant series: {0, 1, 1}.
struct Equilibration {
  std::size_t t0 = 0;      // the first sample of the equilibrated part
  double g = 1.0;          // its statistical inefficiency (float32 precision)
  double n_eff_max = 1.0;  // its N_eff
};
Equilibration detect_equilibration(std::span<const double> x, bool fast = true,
                                   std::size_t nskip = 1);

// Means of consecutive groups of k = ceil(N / max_points) samples (the last N mod k dropped),
// as lib/stats.py's _coarse.
struct Coarsened {
  std::vector<double> values;
  std::size_t group = 1;
};
Coarsened coarsen(std::span<const double> x, std::size_t max_points = kMaxAcfPoints);

// lib/stats.py's SeriesMean: the mean over every (finite) sample, its standard error
// sqrt(var g / N) = s sqrt(g_c / N_c) (s the coarsened series' sample standard deviation, ddof
// 1), g in original samples (k g_c), N_eff = N_c / g_c and the detected equilibration index
// t_eq (in original samples; 0 unless `equilibration`). Fewer than 4 samples: NaN error and g;
// a constant series: error 0, g 1.
struct SeriesMean {
  double mean = 0.0;
  double std_error = 0.0;
  double g = 1.0;
  double n_eff = 0.0;
  std::size_t t_eq = 0;
};
SeriesMean autocorrelated_mean(std::span<const double> x, std::size_t max_points = kMaxAcfPoints,
                               bool equilibration = true);

// The adaptive measuring window (docs/statistics.md, "Adaptive windows"). Every check_every_s
// of simulated time from min_time_s on, the run asks `check_adaptive_window` with each target
// quantity's series from t = 0 up to now. The common transient t0 is the latest of the targets'
// detected equilibration times (autocorrelated_mean's t_eq on the series so far); each target's
// relative error |s.e. / mean| is taken over [t0, now]. The run stops when every target is at
// or below its relative error with at least min_n_eff effective samples and the transient takes
// at most max_transient_fraction of its samples so far, or at cap_s.
struct AdaptiveTarget {
  std::string name;              // e.g. "K", "omega_deg_s"
  double relative_error = 0.05;  // the target |s.e. / mean|
};
struct AdaptiveRule {
  double min_time_s = 2.0;
  double check_every_s = 1.0;
  double cap_s = 46.0;  // the seed's 13 + 33 s
  // 50: the 2 s.e. intervals' coverage is 93-96 % from about 50 effective samples
  // (docs/statistics.md); with 20 it is about 90 %, below when the rule stops at the first check
  // that an underestimated error passes.
  double min_n_eff = 50.0;
  // A transient detected over more than half the samples so far means no steady state yet (on a
  // series that is all transient, the detection puts t0 near the end: a window of a few samples).
  double max_transient_fraction = 0.5;
  std::vector<AdaptiveTarget> targets;
};
struct AdaptiveQuantity {
  std::string name;
  SeriesMean window;            // over [t0, now]
  double relative_error = 0.0;  // |std_error / mean| (inf for a zero mean)
  std::size_t t_eq = 0;         // this quantity's own detected transient
  bool reached = false;         // error, effective samples and transient within the rule's bounds
};
struct AdaptiveDecision {
  bool stop = false;                         // every target reached (or the cap)
  bool at_cap = false;                       // stopped by the cap with a target not reached
  std::size_t t0 = 0;                        // the common transient, in samples from t = 0
  std::vector<AdaptiveQuantity> quantities;  // in the rule's order
};
// `series[i]` is target i's series from t = 0 to now (equal lengths not required); `now_s` the
// simulated time of the check. InputError if the counts of series and targets differ.
AdaptiveDecision check_adaptive_window(const AdaptiveRule& rule,
                                       const std::vector<std::span<const double>>& series,
                                       double now_s);
// InputError naming the field unless min_time_s > 0, check_every_s > 0, cap_s >= min_time_s,
// min_n_eff >= 0, 0 <= max_transient_fraction <= 1 and at least one target, each with
// relative_error > 0.
void validate_adaptive_rule(const AdaptiveRule& rule);
// The check times of a rule: min_time_s, min_time_s + check_every_s, ... below cap_s, then cap_s.
std::vector<double> adaptive_check_times(const AdaptiveRule& rule);

}  // namespace vibro::observe
