// time.adaptive (config/parse_adaptive.cpp): the rule's defaults, the run's length from its cap,
// the targets of a run with and without a vane, and every bad value refused naming its key, the
// value and what was expected.
#include <gtest/gtest.h>

#include <string>

#include "config/dem_config.hpp"
#include "core/errors.hpp"

namespace vibro {
namespace {

const std::string kBox = R"(scene:
  kind: shaken_box
  count: 10
  insert: {radius: 0.01, zmin: 0.0, zmax: 0.05}
  walls: [{type: plane, point: [0, 0, 0]}]
drive: {amplitude: 1.0e-4, frequency: 50}
)";
const std::string kRheometer = "scene: {kind: rheometer, amplitude: 1.0e-5}\n";

config::DemConfig parse(const std::string& yaml) { return config::parse_dem_config(yaml, "."); }

void expect_refused(const std::string& yaml, std::initializer_list<std::string> needles) {
  try {
    parse(yaml);
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const std::string& n : needles) {
      EXPECT_NE(msg.find(n), std::string::npos) << "message '" << msg << "' lacks '" << n << "'";
    }
  }
}

TEST(ParseAdaptive, OffUnlessGiven) {
  const config::DemConfig c = parse(kBox + "time: {dt: 1.0e-5, steps: 100}\n");
  EXPECT_FALSE(c.adaptive.enabled);
  EXPECT_EQ(c.steps, 100);
  EXPECT_EQ(parse(kRheometer).steps, 4600000);  // 13 + 33 s
}

TEST(ParseAdaptive, DefaultsAndTheCapAsTheRunLength) {
  const config::DemConfig c = parse(kRheometer + "time: {dt: 1.0e-5, adaptive: {}}\n");
  EXPECT_TRUE(c.adaptive.enabled);
  EXPECT_EQ(c.adaptive.min_time_s, 2.0);
  EXPECT_EQ(c.adaptive.check_every_s, 1.0);
  EXPECT_EQ(c.adaptive.cap_s, 46.0);
  EXPECT_EQ(c.adaptive.min_n_eff, 50.0);
  EXPECT_EQ(c.adaptive.max_transient_fraction, 0.5);
  EXPECT_EQ(c.adaptive.target_k, 0.05);
  EXPECT_EQ(c.adaptive.target_omega, 0.10);
  EXPECT_EQ(c.steps, 4600000);
  // A value without keys (`adaptive:`) is the same.
  EXPECT_TRUE(parse(kRheometer + "time:\n  adaptive:\n").adaptive.enabled);

  const config::DemConfig g = parse(kRheometer +
                                    "time:\n  dt: 2.0e-5\n  adaptive: {targets: {omega: 0.2}, "
                                    "min_time: 0.5, check_every: 0.25, cap: 3, min_n_eff: 20, "
                                    "max_transient_fraction: 0.3}\n");
  EXPECT_EQ(g.adaptive.target_k, 0.0);  // the targets given replace the defaults
  EXPECT_EQ(g.adaptive.target_omega, 0.2);
  EXPECT_EQ(g.adaptive.min_time_s, 0.5);
  EXPECT_EQ(g.adaptive.check_every_s, 0.25);
  EXPECT_EQ(g.adaptive.cap_s, 3.0);
  EXPECT_EQ(g.adaptive.min_n_eff, 20.0);
  EXPECT_EQ(g.adaptive.max_transient_fraction, 0.3);
  EXPECT_EQ(g.steps, 150000);
}

TEST(ParseAdaptive, OmegaIsNoTargetWithoutAVane) {
  const config::DemConfig box = parse(kBox + "time: {adaptive: {min_time: 0.1, cap: 1}}\n");
  EXPECT_EQ(box.adaptive.target_k, 0.05);
  EXPECT_EQ(box.adaptive.target_omega, 0.0);
  EXPECT_EQ(box.steps, 100000);
  const config::DemConfig no_vane = parse(
      "scene: {kind: rheometer, vane: false}\ntime: {adaptive: {targets: {K: 0.1, omega: 0.1}}}\n");
  EXPECT_EQ(no_vane.adaptive.target_k, 0.1);
  EXPECT_EQ(no_vane.adaptive.target_omega, 0.0);
  expect_refused(kBox + "time: {adaptive: {targets: {omega: 0.1}}}\n",
                 {"time.adaptive.targets", "no vane", "K"});
}

TEST(ParseAdaptive, FixedLengthsBesideItAreRefused) {
  for (const char* key : {"transient: 13", "measure: 33", "steps: 10", "duration: 0.1"}) {
    const std::string k = std::string(key).substr(0, std::string(key).find(':'));
    expect_refused(kRheometer + "time: {adaptive: {}, " + key + "}\n",
                   {"time." + k, "time.adaptive"});
  }
  expect_refused(kBox + "time: {steps: 10, adaptive: {}}\n", {"time.steps", "adaptive"});
}

TEST(ParseAdaptive, BadValuesNameTheKey) {
  auto with = [](const std::string& adaptive) {
    return kRheometer + "time: {dt: 1.0e-5, adaptive: " + adaptive + "}\n";
  };
  expect_refused(with("true"), {"time.adaptive", "'true'", "map"});
  expect_refused(with("{min_time: 0}"), {"time.adaptive.min_time", "0", "positive"});
  expect_refused(with("{min_time: 1.0e-6}"), {"time.adaptive.min_time", "1e-06", "time.dt"});
  expect_refused(with("{check_every: -1}"), {"time.adaptive.check_every", "-1", "positive"});
  expect_refused(with("{check_every: 1.0e-6}"), {"time.adaptive.check_every", "time.dt"});
  expect_refused(with("{cap: 1}"), {"time.adaptive.cap", "1 s", "time.adaptive.min_time = 2"});
  expect_refused(with("{cap: .inf}"), {"time.adaptive.cap", "finite"});
  expect_refused(with("{cap: 1.0e9}"), {"time.adaptive.cap", "steps"});
  expect_refused(with("{min_n_eff: -5}"), {"time.adaptive.min_n_eff", "-5", ">= 0"});
  expect_refused(with("{max_transient_fraction: 1.5}"),
                 {"time.adaptive.max_transient_fraction", "1.5", "[0, 1]"});
  expect_refused(with("{min_neff: 50}"), {"time.adaptive.min_neff", "not a known key"});
  expect_refused(with("{targets: {K: 0}}"), {"time.adaptive.targets.K", "0", "positive"});
  expect_refused(with("{targets: {K: five}}"), {"time.adaptive.targets.K", "five", "number"});
  expect_refused(with("{targets: {eta: 0.1}}"), {"time.adaptive.targets.eta", "not a known key"});
  expect_refused(with("{targets: {}}"), {"time.adaptive.targets", "empty"});
  expect_refused(with("{targets: [K]}"), {"time.adaptive.targets", "list", "map"});
}

}  // namespace
}  // namespace vibro
