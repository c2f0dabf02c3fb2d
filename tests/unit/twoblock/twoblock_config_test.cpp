// The two-block config parser on the shared checks (config::YamlMap, config::load_config_file):
// the shipped configs parse to the values they spell out, and every class of bad input (unknown
// key, wrong type, out of range, missing key, anchor or alias, oversized file) is an InputError
// naming the key, the value and what was expected.
#include "twoblock/twoblock_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <string>

#include "core/errors.hpp"
#include "unit/scratch_dir_fixture.hpp"

namespace vibro::twoblock {
namespace {

const std::string kTwoBlock = R"(model: {beta: 1, k1: 1, k2: 1, gamma: 5, l0: 1, mass: 1}
drive: {A: 0.037, F_P: 0.0123}
sweep: {f: [0.45, 0.83]}
transient_periods: 40
measure_periods: 40
tolerance: 1.0e-9
)";

const std::string kOneParticle = R"(model: {kind: one_particle, beta: 1, gamma0: [1, 4]}
drive: {A: 0.01}
sweep: {f: [0.1, 0.3]}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  if (pos == std::string::npos)
    ADD_FAILURE() << "test setup: '" << from << "' not in config";
  else
    text.replace(pos, from.size(), to);
  return text;
}

// The InputError message of parsing `yaml` (empty if it parses).
std::string error_of(const std::string& yaml) {
  try {
    parse_twoblock_config(YAML::Load(yaml));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_refused(const std::string& yaml, std::initializer_list<std::string> needles) {
  const std::string msg = error_of(yaml);
  ASSERT_FALSE(msg.empty()) << "accepted:\n" << yaml;
  for (const auto& n : needles) EXPECT_NE(msg.find(n), std::string::npos) << n << " in: " << msg;
}

std::string source_path(const std::string& relative) {
  return std::string(VIBRO_SOURCE_DIR) + "/" + relative;
}

TEST(TwoBlockConfig, ShippedConfigsParse) {
  for (const char* name :
       {"workflow/config/twoblock/fig7.yaml", "workflow/config/twoblock/fig8_hertz.yaml",
        "workflow/config/twoblock/fig8_hertz_length.yaml",
        "workflow/config/twoblock/fig8_hooke.yaml",
        "workflow/config/twoblock/one_particle_energy.yaml", "tests/fuzz/corpus/twoblock.yaml",
        "tests/fuzz/corpus/one_particle.yaml"}) {
    EXPECT_NO_THROW(load_twoblock_config(source_path(name))) << name;
  }
  const TwoBlockConfig fig7 =
      load_twoblock_config(source_path("workflow/config/twoblock/fig7.yaml"));
  EXPECT_EQ(fig7.kind, ModelKind::kTwoBlock);
  EXPECT_EQ(fig7.two_block.beta, 1.5);
  EXPECT_EQ(fig7.sweep_variable, SweepVariable::kReducedAcceleration);
  ASSERT_EQ(fig7.sweep_values.size(), 60u);
  EXPECT_EQ(fig7.sweep_values.front(), 0.003);
  EXPECT_DOUBLE_EQ(fig7.sweep_values.back(), 30.0);
  EXPECT_EQ(fig7.amplitudes, (std::vector<double>{0.03, 0.1, 0.3}));
  EXPECT_EQ(fig7.forces, (std::vector<double>{0.01, 0.1}));
  EXPECT_EQ(fig7.measure.irregular_periods, 400);
  EXPECT_EQ(fig7.measure.tolerance, 1e-9);
  const TwoBlockConfig length =
      load_twoblock_config(source_path("workflow/config/twoblock/fig8_hertz_length.yaml"));
  EXPECT_EQ(length.two_block.law, SpringLaw::kLength);
}

TEST(TwoBlockConfig, DefaultsAndValueForms) {
  const TwoBlockConfig c = parse_twoblock_config(YAML::Load(R"(model: {beta: 1.5}
drive: {A: [0.001, 0.1], F_P: 0.1}
sweep: {f: {min: 1, max: 4, n: 4}}
)"));
  EXPECT_EQ(c.two_block.law, SpringLaw::kCompression);
  EXPECT_EQ(c.two_block.k1, 1.0);
  EXPECT_EQ(c.two_block.gamma, 5.0);
  EXPECT_EQ(c.forces, std::vector<double>{0.1});
  EXPECT_EQ(c.sweep_values, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(c.measure.transient_periods, MeasureSettings{}.transient_periods);
  EXPECT_EQ(c.energy.tolerance, MeasureSettings{}.tolerance);
  const TwoBlockConfig log = parse_twoblock_config(
      YAML::Load(replace(kTwoBlock, "f: [0.45, 0.83]", "f: {min: 0.1, max: 10, n: 3, log: true}")));
  ASSERT_EQ(log.sweep_values.size(), 3u);
  EXPECT_DOUBLE_EQ(log.sweep_values[1], 1.0);
  const TwoBlockConfig one = parse_twoblock_config(YAML::Load(kOneParticle));
  EXPECT_EQ(one.kind, ModelKind::kOneParticle);
  EXPECT_EQ(one.gamma0_values, (std::vector<double>{1, 4}));
  EXPECT_EQ(one.one_particle.alpha, 0.67);
  EXPECT_TRUE(one.forces.empty());
}

TEST(TwoBlockConfig, UnknownKeysAreRefusedNamingTheKnownOnes) {
  expect_refused(kTwoBlock + "extra_key: 3\n",
                 {"config key 'extra_key' is not a known key here", "measure_periods", "sweep"});
  expect_refused(replace(kTwoBlock, "mass: 1}", "mass: 1, colour: red}"),
                 {"config key 'model.colour' is not a known key here", "expected one of:", "k2"});
  expect_refused(replace(kTwoBlock, "F_P: 0.0123}", "F_P: 0.0123, f: 1}"), {"'drive.f'"});
  expect_refused(replace(kTwoBlock, "f: [0.45, 0.83]", "f: {min: 0.1, max: 1, n: 2, step: 1}"),
                 {"'sweep.f.step' is not a known key here", "log, max, min, n"});
  // Keys of the other model.
  expect_refused(replace(kOneParticle, "beta: 1,", "beta: 1, k2: 1,"), {"'model.k2'"});
  expect_refused(replace(kOneParticle, "drive: {A: 0.01}", "drive: {A: 0.01, F_P: 1}"),
                 {"'drive.F_P' is not a known key here"});
  expect_refused(replace(kOneParticle, "sweep: {f: [0.1, 0.3]}", "sweep: {Gamma: [0.1, 0.3]}"),
                 {"'sweep.f': missing (required)", "unrecognised keys here: 'Gamma'"});
}

TEST(TwoBlockConfig, WrongTypesAreRefused) {
  expect_refused(replace(kTwoBlock, "gamma: 5", "gamma: five"),
                 {"config key 'model.gamma': is 'five', expected a number"});
  expect_refused(replace(kTwoBlock, "measure_periods: 40", "measure_periods: 2.5"),
                 {"config key 'measure_periods': is '2.5', expected an integer"});
  expect_refused(replace(kTwoBlock, "F_P: 0.0123", "F_P: yes"),
                 {"config key 'drive.F_P': is 'yes', expected a number"});
  expect_refused(replace(kTwoBlock, "f: [0.45, 0.83]", "f: [0.45, [1]]"),
                 {"config key 'sweep.f[1]': is a list of 1, expected a number"});
  expect_refused(replace(kTwoBlock, "f: [0.45, 0.83]", "f: {min: 0.1, max: 1, n: 2, log: maybe}"),
                 {"config key 'sweep.f.log': is 'maybe', expected true or false"});
  expect_refused(replace(kTwoBlock, "drive: {A: 0.037, F_P: 0.0123}", "drive: 3"),
                 {"'drive' is '3', expected a map of keys"});
  expect_refused(replace(kTwoBlock, "f: [0.45, 0.83]", "f:"),
                 {"config key 'sweep.f': is nothing, expected a positive number"});
  expect_refused("- 1\n- 2\n", {"expected a map of keys"});
  for (const char* bad : {".nan", ".inf", "-.inf"}) {
    expect_refused(replace(kTwoBlock, "k2: 1,", std::string("k2: ") + bad + ","),
                   {"config key 'model.k2'", "expected a finite number"});
    expect_refused(replace(kTwoBlock, "0.83]", std::string(bad) + "]"),
                   {"config key 'sweep.f[1]'", "expected a finite number"});
  }
}

TEST(TwoBlockConfig, OutOfRangeValuesAreRefused) {
  expect_refused(replace(kTwoBlock, "k1: 1,", "k1: -1,"),
                 {"config key 'model.k1': is -1, expected a positive number"});
  expect_refused(replace(kTwoBlock, "[0.45, 0.83]", "[0.45, 0]"),
                 {"config key 'sweep.f[1]': is 0, expected a positive number"});
  expect_refused(replace(kTwoBlock, "[0.45, 0.83]", "[]"),
                 {"config key 'sweep.f': is an empty list, expected a non-empty list"});
  expect_refused(replace(kTwoBlock, "beta: 1,", "beta: 2,"),
                 {"config key 'model.beta': is '2', expected 1 (Hooke) or 1.5 (Hertz)"});
  expect_refused(replace(kTwoBlock, "beta: 1,", "beta: 1, spring: rubber,"),
                 {"config key 'model.spring': is 'rubber', expected one of: compression, length"});
  expect_refused(replace(kTwoBlock, "beta: 1,", "kind: three_block, beta: 1,"),
                 {"config key 'model.kind': is 'three_block', expected one of: two_block"});
  expect_refused(replace(kTwoBlock, "tolerance: 1.0e-9", "tolerance: 1.0e-3"),
                 {"config key 'tolerance': is 0.001, expected a number in [1e-14, 0.0001]"});
  expect_refused(replace(kTwoBlock, "transient_periods: 40", "transient_periods: 0"),
                 {"config key 'transient_periods': is 0, expected an integer in [1, 100000000]"});
  expect_refused(replace(kTwoBlock, "measure_periods: 40", "measure_periods: 1"),
                 {"config key 'measure_periods': is 1, expected an integer in [2,"});
  expect_refused(kTwoBlock + "max_transient_time: -1\n",
                 {"config key 'max_transient_time': is -1, expected a number >= 0"});
  expect_refused(replace(kOneParticle, "gamma0: [1, 4]", "gamma0: [1, 4], alpha: -0.5"),
                 {"config key 'model.alpha': is -0.5, expected a number >= 0"});
  const auto range = [](const std::string& r) {
    return replace(kTwoBlock, "f: [0.45, 0.83]", "f: " + r);
  };
  expect_refused(range("{min: 0.5, max: 0.1, n: 3}"),
                 {"config key 'sweep.f.max': is 0.1, expected a number >= sweep.f.min (0.5)"});
  expect_refused(range("{min: 0.1, max: 0.5, n: 0}"),
                 {"config key 'sweep.f.n': is 0, expected an integer in [1, 1000000]"});
  expect_refused(range("{min: 0.1, max: 0.5, n: 1}"),
                 {"config key 'sweep.f.n': is 1, expected an integer >= 2 when min != max"});
  expect_refused(range("{min: 0, max: 0.5, n: 3}"),
                 {"config key 'sweep.f.min': is 0, expected a positive number"});
  // The checks between keys stay the two-block parser's own.
  expect_refused(replace(kTwoBlock, "[0.45, 0.83]", "1.0e-10"), {"config key 'sweep.f' is 1e-10"});
  expect_refused(replace(kTwoBlock, "gamma: 5", "gamma: 9.2e18"),
                 {"config key 'model.gamma' is 9.2e+18", "expected at most"});
}

TEST(TwoBlockConfig, MissingKeysAreRefused) {
  expect_refused("", {"config key 'model': missing (required), expected a map of keys"});
  // A missing key names as unrecognised only keys the parser does not read.
  EXPECT_EQ(error_of(replace(kTwoBlock, "sweep: {f: [0.45, 0.83]}\n", "")),
            "config key 'sweep': missing (required), expected a map of keys");
  EXPECT_EQ(error_of(replace(kTwoBlock, "model: {", "modle: {")),
            "config key 'model': missing (required), expected a map of keys; unrecognised keys "
            "here: 'modle'");
  EXPECT_EQ(error_of(replace(kTwoBlock, "A: 0.037, ", "")),
            "config key 'drive.A': missing (required), expected a positive number, a list of them "
            "or {min, max, n, log}");
  EXPECT_EQ(error_of(replace(kOneParticle, "beta: 1, ", "")),
            "config key 'model.beta': missing (required), expected 1 (Hooke) or 1.5 (Hertz)");
  EXPECT_EQ(error_of(replace(kTwoBlock, "f: [0.45, 0.83]", "f: {max: 1, n: 3}")),
            "config key 'sweep.f.min': missing (required), expected a number");
  EXPECT_EQ(error_of(replace(kTwoBlock, "beta: 1, ", "")),
            "config key 'model.beta': missing (required), expected 1 (Hooke) or 1.5 (Hertz)");
  expect_refused(replace(kTwoBlock, "beta: 1,", "bta: 1,"),
                 {"config key 'model.beta': missing", "unrecognised keys here: 'bta'"});
  expect_refused(replace(kTwoBlock, "F_P: 0.0123", "F: 0.0123"),
                 {"config key 'drive.F_P': missing (required)", "unrecognised keys here: 'F'"});
  expect_refused(replace(kTwoBlock, "f: [0.45, 0.83]", "F: [0.45, 0.83]"),
                 {"config key 'sweep.f': missing (required), expected exactly one of sweep.f or "
                  "sweep.Gamma"});
  expect_refused(replace(kTwoBlock, "f: [0.45, 0.83]", "f: [0.45, 0.83], Gamma: 1"),
                 {"config key 'sweep.Gamma': is '1' beside sweep.f, expected exactly one"});
  expect_refused(replace(kTwoBlock, "f: [0.45, 0.83]", "f: {min: 0.1, n: 3}"),
                 {"config key 'sweep.f.max': missing (required)"});
}

class TwoBlockConfigFile : public vibro::testing::ScratchDirTest {
 protected:
  TwoBlockConfigFile() : ScratchDirTest("vibro_twoblock_config_") {}
  // The InputError message of loading `text` from a file (empty if it loads).
  std::string file_error(const std::string& text) {
    const std::string file = path("config.yaml");
    std::ofstream(file) << text;
    try {
      load_twoblock_config(file);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(TwoBlockConfigFile, AnchorsAliasesAndRepeatedKeysAreRefused) {
  EXPECT_EQ(file_error(kTwoBlock), "");
  const std::string anchored = "defaults: &d {beta: 1}\n" + kTwoBlock;
  std::string msg = file_error(anchored);
  EXPECT_NE(msg.find("line 1 holds an anchor ('&name')"), std::string::npos) << msg;
  EXPECT_NE(msg.find("config file '"), std::string::npos) << msg;
  msg = file_error(
      replace(kTwoBlock, "drive: {A: 0.037, F_P: 0.0123}", "drive: {A: &a 0.037, F_P: *a}"));
  EXPECT_NE(msg.find("line 2 holds an anchor"), std::string::npos) << msg;
  msg = file_error(kTwoBlock + "model: {beta: 1.5}\n");
  EXPECT_NE(msg.find("key 'model' is given twice"), std::string::npos) << msg;
  msg = file_error(kTwoBlock + "---\n" + kTwoBlock);
  EXPECT_NE(msg.find("holds 2 YAML documents"), std::string::npos) << msg;
}

TEST_F(TwoBlockConfigFile, ConfigsOverFourMebibytesAreRefused) {
  const std::string padding((4u << 20) + 1, '#');
  const std::string msg = file_error(kTwoBlock + padding + "\n");
  EXPECT_NE(msg.find("expected at most 4194304"), std::string::npos) << msg;
  EXPECT_EQ(file_error(kTwoBlock + "# a short comment\n"), "");
}

}  // namespace
}  // namespace vibro::twoblock
