#pragma once
// Checked access to a YAML map: every lookup knows its dotted path ("scene.walls[2].radius"),
// wrong types and out-of-range values raise InputError naming the key, the value and what was
// expected, and `finish()` rejects keys nobody asked for (unknown keys are errors).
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
  std::string key_path(const std::string& key) const;

  double number(const std::string& key, std::optional<double> fallback = std::nullopt);
  double positive(const std::string& key, std::optional<double> fallback = std::nullopt);
  double non_negative(const std::string& key, std::optional<double> fallback = std::nullopt);
  std::int64_t integer(const std::string& key, std::optional<std::int64_t> fallback = std::nullopt);
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string text(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     std::optional<std::string> fallback = std::nullopt);
  Vec3 vec3(const std::string& key, std::optional<Vec3> fallback = std::nullopt);
  std::vector<double> numbers(const std::string& key, std::size_t expected_size);
  YamlMap map(const std::string& key);  // an absent key yields an empty map
  YAML::Node raw(const std::string& key);

  // Throws for every key present in the YAML but never looked up.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  YAML::Node require(const std::string& key);
  std::string missing(const std::string& what) const;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> used_;
};

std::string describe(const YAML::Node& n);

}  // namespace vibro::config
