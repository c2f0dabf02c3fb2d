// config::YamlMap, the checked map access both config parsers share (DEM and two-block): each
// accessor's refusal names the key's dotted path, the value and what was expected; finish()
// refuses a key nobody asked for and names the keys that were asked for; load_config_file reads
// with the 4 MiB limit and refuses anchors and aliases.
#include "config/yaml_access.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <string>

#include "core/errors.hpp"
#include "unit/scratch_dir_fixture.hpp"

namespace vibro::config {
namespace {

// The InputError message of `f` on the map `yaml` at path "sec" (empty if it does not throw).
std::string error_of(const std::string& yaml, const std::function<void(YamlMap&)>& f) {
  YamlMap m(YAML::Load(yaml), "sec");
  try {
    f(m);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlAccess, NumberInNamesTheRange) {
  YamlMap m(YAML::Load("{a: 0.5}"), "sec");
  EXPECT_EQ(m.number_in("a", 0.0, 1.0), 0.5);
  EXPECT_EQ(m.number_in("b", 0.0, 1.0, 0.25), 0.25);
  EXPECT_EQ(error_of("{a: 2}", [](YamlMap& s) { s.number_in("a", 1e-14, 1e-4); }),
            "config key 'sec.a': is 2, expected a number in [1e-14, 0.0001]");
  EXPECT_EQ(error_of("{a: x}", [](YamlMap& s) { s.number_in("a", 0, 1); }),
            "config key 'sec.a': is 'x', expected a number");
}

TEST(YamlAccess, IntegerInNamesTheRange) {
  YamlMap m(YAML::Load("{n: 7}"), "sec");
  EXPECT_EQ(m.integer_in("n", 1, 10), 7);
  EXPECT_EQ(m.integer_in("k", 1, 10, 3), 3);
  EXPECT_EQ(error_of("{n: 0}", [](YamlMap& s) { s.integer_in("n", 1, 10); }),
            "config key 'sec.n': is 0, expected an integer in [1, 10]");
  EXPECT_EQ(error_of("{n: 2.5}", [](YamlMap& s) { s.integer_in("n", 1, 10); }),
            "config key 'sec.n': is '2.5', expected an integer");
}

TEST(YamlAccess, PositiveNumbersNameTheElement) {
  YamlMap m(YAML::Load("{f: [0.5, 2]}"), "sweep");
  EXPECT_EQ(m.positive_numbers("f"), (std::vector<double>{0.5, 2}));
  const auto list = [](YamlMap& s) { s.positive_numbers("f"); };
  EXPECT_EQ(error_of("{f: [1, 0]}", list),
            "config key 'sec.f[1]': is 0, expected a positive number");
  EXPECT_EQ(error_of("{f: [1, .nan]}", list),
            "config key 'sec.f[1]': is '.nan', expected a finite number");
  EXPECT_EQ(error_of("{f: [a]}", list), "config key 'sec.f[0]': is 'a', expected a number");
  EXPECT_EQ(error_of("{f: []}", list),
            "config key 'sec.f': is an empty list, expected a non-empty list of positive numbers");
  EXPECT_EQ(error_of("{f: 1}", list),
            "config key 'sec.f': is '1', expected a non-empty list of positive numbers");
  EXPECT_EQ(error_of("{g: [1]}", list),
            "config key 'sec.f': missing (required), expected a non-empty list of positive "
            "numbers; unrecognised keys here: 'g'");
}

TEST(YamlAccess, RequiredMapAndFailMissing) {
  EXPECT_EQ(error_of("{a: 1}", [](YamlMap& s) { s.required_map("m"); }),
            "config key 'sec.m': missing (required), expected a map of keys; unrecognised keys "
            "here: 'a'");
  EXPECT_EQ(error_of("{m: 1}", [](YamlMap& s) { s.required_map("m"); }),
            "'sec.m' is '1', expected a map of keys");
  EXPECT_EQ(error_of("{m: {x: 2}}", [](YamlMap& s) { EXPECT_TRUE(s.required_map("m").has("x")); }),
            "");
  EXPECT_EQ(error_of("{}", [](YamlMap& s) { s.fail_missing("b", "1 or 2"); }),
            "config key 'sec.b': missing (required), expected 1 or 2");
}

TEST(YamlAccess, WillReadKeepsKeysOutOfTheUnrecognisedList) {
  EXPECT_EQ(error_of("{b: 1, x: 2}", [](YamlMap& s) { s.number("a"); }),
            "config key 'sec.a': missing (required), expected a number; unrecognised keys here: "
            "'b', 'x'");
  EXPECT_EQ(error_of("{b: 1, x: 2}",
                     [](YamlMap& s) {
                       s.will_read({"a", "b"});
                       s.number("a");
                     }),
            "config key 'sec.a': missing (required), expected a number; unrecognised keys here: "
            "'x'");
}

TEST(YamlAccess, FinishNamesTheKeysAskedFor) {
  EXPECT_EQ(error_of("{a: 1, c: 2}",
                     [](YamlMap& s) {
                       s.number("a");
                       s.has("b");
                       s.finish();
                     }),
            "config key 'sec.c' is not a known key here, expected one of: a, b");
  EXPECT_EQ(error_of("{c: 2}", [](YamlMap& s) { s.finish(); }),
            "config key 'sec.c' is not a known key here");
  EXPECT_EQ(error_of("{a: 1}",
                     [](YamlMap& s) {
                       s.number("a");
                       s.finish();
                     }),
            "");
}

class ConfigFile : public vibro::testing::ScratchDirTest {
 protected:
  ConfigFile() : ScratchDirTest("vibro_yaml_access_") {}
  std::string load_error(const std::string& text) {
    const std::string file = path("c.yaml");
    std::ofstream(file) << text;
    try {
      load_config_file(file);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(ConfigFile, LoadsOneStrictDocument) {
  EXPECT_EQ(load_error("a: 1\nb: [1, 2]\n"), "");
  const std::string file = path("c.yaml");
  EXPECT_EQ(load_config_file(file)["b"][1].as<int>(), 2);
  EXPECT_NE(load_error("a: &x 1\nb: *x\n").find("': line 1 holds an anchor ('&name')"),
            std::string::npos);
  EXPECT_NE(load_error("a: 1\na: 2\n").find("key 'a' is given twice"), std::string::npos);
  const std::string big = load_error("a: 1\n" + std::string((4u << 20) + 1, '#') + "\n");
  EXPECT_NE(big.find("config file '" + file + "' is"), std::string::npos) << big;
  EXPECT_NE(big.find("expected at most 4194304"), std::string::npos) << big;
}

}  // namespace
}  // namespace vibro::config
