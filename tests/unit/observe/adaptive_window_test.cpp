// The adaptive window as the run loop drives it (observe/adaptive_window): its check steps, the
// stop found by feeding stored series sample by sample (against lib/adaptive_window.py's answer
// on them, tests/unit/observe/data/autocorrelation_reference.csv), the same answer when a
// resumed run asks again at the stopping step, the cap, and the /summary keys.
#include "observe/adaptive_window.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "unit/observe/reference_data.hpp"

namespace vibro::observe {
namespace {

using reference_data::read_columns;
using reference_data::read_reference;

// The reference script's RULE (make_autocorrelation_reference.py): two of the stored series,
// sampled every 0.01 s.
AdaptiveRule reference_rule() {
  AdaptiveRule rule;
  rule.min_time_s = 2.0;
  rule.check_every_s = 1.0;
  rule.cap_s = 20.0;
  rule.min_n_eff = 20.0;
  rule.max_transient_fraction = 0.5;
  rule.targets = {{"transient", 0.0035}, {"ar09", 0.0035}};
  return rule;
}

// Steps the window as dem_run's loop does: a sample every `every` steps from step 0, a check at
// each check step on the samples so far. Returns the stopping step.
std::int64_t run_loop(AdaptiveWindow& w, const std::vector<std::vector<double>>& full,
                      std::int64_t every, std::int64_t last_step) {
  std::vector<std::vector<double>> kept(full.size());
  for (std::int64_t k = 0; k <= last_step; ++k) {
    if (k % every == 0) {
      for (std::size_t i = 0; i < full.size(); ++i) {
        const auto n = static_cast<std::size_t>(k / every);
        if (n < full[i].size()) kept[i].push_back(full[i][n]);
      }
    }
    if (k == 0 || !w.due(k)) continue;
    std::vector<std::span<const double>> series(kept.begin(), kept.end());
    if (w.check_series(k, series)) return k;
  }
  return -1;
}

TEST(AdaptiveWindow, CheckStepsAreTheNearestStepsOfTheCheckTimes) {
  AdaptiveRule rule = reference_rule();
  rule.min_time_s = 0.02;
  rule.check_every_s = 0.01;
  rule.cap_s = 0.055;
  const AdaptiveWindow w(rule, 1e-3, 5);
  EXPECT_EQ(w.check_steps(), (std::vector<std::int64_t>{20, 30, 40, 50, 55}));
  EXPECT_TRUE(w.due(30));
  EXPECT_FALSE(w.due(31));
  AdaptiveWindow v(rule, 1e-3, 5);
  const std::vector<double> x(20, 1.0);
  EXPECT_THROW(v.check_series(31, {x, x}), InputError);
  EXPECT_THROW(AdaptiveWindow(rule, 1e-3, 0), InputError);
}

TEST(AdaptiveWindow, StopsWhereThePythonRuleStops) {
  const auto series = read_columns("autocorrelation_series.csv");
  const auto ref = read_reference();
  const std::vector<std::vector<double>> full = {series.at("transient"), series.at("ar09")};
  // dt 1 ms and a sample every 10 steps: the reference's spacing of 0.01 s.
  AdaptiveWindow w(reference_rule(), 1e-3, 10);
  const std::int64_t stop = run_loop(w, full, 10, 20000);
  ASSERT_TRUE(w.stopped());
  EXPECT_EQ(static_cast<double>(stop) * 1e-3, ref.at("rule.t_stop"));
  EXPECT_EQ(w.stop_step(), stop);
  EXPECT_EQ(static_cast<double>(w.window_start()), ref.at("rule.t0"));
  EXPECT_FALSE(w.decision().at_cap);
  for (const AdaptiveQuantity& q : w.decision().quantities) {
    const std::string p = "rule." + q.name + ".";
    EXPECT_NEAR(q.window.mean, ref.at(p + "mean"), 1e-10 * std::abs(ref.at(p + "mean")));
    EXPECT_NEAR(q.window.std_error, ref.at(p + "se"), 1e-10 * ref.at(p + "se"));
    EXPECT_NEAR(q.relative_error, ref.at(p + "rel_err"), 1e-10 * ref.at(p + "rel_err"));
  }
  std::map<std::string, double> v;
  std::map<std::string, std::string> strings;
  w.add_summary(v, strings);
  EXPECT_EQ(v.at("adaptive_window"), 1.0);
  EXPECT_EQ(v.at("adaptive_checks"), ref.at("rule.checks"));
  EXPECT_EQ(v.at("adaptive_stop_time_s"), 17.0);
  EXPECT_EQ(v.at("adaptive_fraction_steps"), 17.0 / 20.0);
  EXPECT_EQ(v.at("adaptive_t0_s"), ref.at("rule.t0") * 10 * 1e-3);
  EXPECT_EQ(v.at("adaptive_transient_mean"), w.decision().quantities[0].window.mean);
  EXPECT_EQ(v.at("adaptive_ar09_target"), 0.0035);
  EXPECT_EQ(strings.at("adaptive_stopped_by"), "targets");
  EXPECT_NE(w.stop_line().find("stopped by the targets at t = 17 s"), std::string::npos)
      << w.stop_line();

  // A resumed run asks again at the step of its checkpoint: at an earlier check it goes on, at
  // the stopping step it stops with the same decision, bit for bit.
  const auto n = static_cast<std::size_t>(stop / 10) + 1;
  AdaptiveWindow again(reference_rule(), 1e-3, 10);
  const std::vector<std::span<const double>> so_far = {std::span(full[0]).first(n),
                                                       std::span(full[1]).first(n)};
  EXPECT_FALSE(again.check_series(stop - 1000, so_far));
  ASSERT_TRUE(again.check_series(stop, so_far));
  std::map<std::string, double> v2;
  std::map<std::string, std::string> strings2;
  again.add_summary(v2, strings2);
  EXPECT_EQ(v2, v);
  EXPECT_EQ(strings2, strings);
}

TEST(AdaptiveWindow, AnUnreachableTargetRunsToTheCap) {
  const auto series = read_columns("autocorrelation_series.csv");
  AdaptiveRule rule = reference_rule();
  rule.targets = {{"ar09", 1e-6}};
  AdaptiveWindow w(rule, 1e-3, 10);
  const std::int64_t stop = run_loop(w, {series.at("ar09")}, 10, 20000);
  EXPECT_EQ(stop, 20000);
  EXPECT_TRUE(w.decision().at_cap);
  std::map<std::string, double> v;
  std::map<std::string, std::string> strings;
  w.add_summary(v, strings);
  EXPECT_EQ(strings.at("adaptive_stopped_by"), "cap");
  EXPECT_EQ(v.at("adaptive_fraction_steps"), 1.0);
  EXPECT_EQ(v.at("adaptive_checks"), 19.0);  // 2, 3, ..., 19 and the cap 20
  EXPECT_NE(w.stop_line().find("not reached"), std::string::npos) << w.stop_line();
}

TEST(AdaptiveWindow, RuleFromTheConfig) {
  config::AdaptiveWindowSpec spec;
  spec.target_omega = 0.0;
  AdaptiveRule rule = adaptive_rule(spec);
  ASSERT_EQ(rule.targets.size(), 1U);
  EXPECT_EQ(rule.targets[0].name, "K");
  spec.target_omega = 0.2;
  rule = adaptive_rule(spec);
  ASSERT_EQ(rule.targets.size(), 2U);
  EXPECT_EQ(rule.targets[1].name, "omega");
  EXPECT_EQ(rule.targets[1].relative_error, 0.2);
  EXPECT_EQ(rule.cap_s, 46.0);
}

}  // namespace
}  // namespace vibro::observe
