#pragma once
// Checked access to a YAML map: every lookup knows its dotted path ("scene.walls[2].radius"),
// wrong types and out-of-range values raise InputError naming the key, the value and what was
// expected, and `finish()` rejects keys nobody asked for (unknown keys are errors), naming the
// keys that were asked for. Shared by the DEM and two-block config parsers (library vibro_input).
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/vec3.hpp"

namespace vibro::config {

class YamlMap {
 public:
  YamlMap(const YAML::Node& node, std::string path);

  const std::string& path() const { return path_; }
  bool has(const std::string& key);
  // Looks `keys` up ahead of reading them (has() of each), so that a required key found missing
  // names as unrecognised only the keys outside them.
  void will_read(const std::vector<std::string>& keys);
  std::string key_path(const std::string& key) const;

  double number(const std::string& key, std::optional<double> fallback = std::nullopt);
  double positive(const std::string& key, std::optional<double> fallback = std::nullopt);
  double non_negative(const std::string& key, std::optional<double> fallback = std::nullopt);
  // A number in [lo, hi].
  double number_in(const std::string& key, double lo, double hi,
                   std::optional<double> fallback = std::nullopt);
  std::int64_t integer(const std::string& key, std::optional<std::int64_t> fallback = std::nullopt);
  // An integer in [lo, hi].
  std::int64_t integer_in(const std::string& key, std::int64_t lo, std::int64_t hi,
                          std::optional<std::int64_t> fallback = std::nullopt);
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string text(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     std::optional<std::string> fallback = std::nullopt);
  Vec3 vec3(const std::string& key, std::optional<Vec3> fallback = std::nullopt);
  std::vector<double> numbers(const std::string& key, std::size_t expected_size);
  // A non-empty list of positive numbers (required); an element is named 'key[i]'.
  std::vector<double> positive_numbers(const std::string& key);
  YamlMap map(const std::string& key);           // an absent key yields an empty map
  YamlMap required_map(const std::string& key);  // an absent key is an error
  YAML::Node raw(const std::string& key);

  // Throws for the first key present in the YAML but never looked up.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  // "missing (required), expected <what>", with the keys of this map nobody asked for.
  [[noreturn]] void fail_missing(const std::string& key, const std::string& what) const;

 private:
  YAML::Node require(const std::string& key);
  std::string missing(const std::string& what) const;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> used_;   // keys looked up and present
  std::set<std::string> asked_;  // keys looked up, present or not
};

std::string describe(const YAML::Node& n);

// The YAML document of the config file `path`: read with the config size limit
// (io::kMaxConfigBytes, 4 MiB; io/input_file.hpp), then parsed as exactly one document without
// anchors, aliases or repeated keys (config/yaml_document.hpp). Errors name "config file 'path'".
YAML::Node load_config_file(const std::string& path);

}  // namespace vibro::config
