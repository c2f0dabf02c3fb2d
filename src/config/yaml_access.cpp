#include "config/yaml_access.hpp"

#include <cmath>
#include <sstream>

#include "config/yaml_document.hpp"
#include "io/input_file.hpp"

namespace vibro::config {
namespace {

// The finite number at `n`, else InputError naming `path` (the key's dotted path). No config key
// has a meaning for NaN or infinity (an open wall end is the key's absence): refusing them here
// keeps them out of every position, time and count downstream.
double finite_number(const YAML::Node& n, const std::string& path) {
  double v = 0.0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError("config key '" + path + "': is " + describe(n) + ", expected a number");
  }
  if (!std::isfinite(v)) {
    throw InputError("config key '" + path + "': is " + describe(n) + ", expected a finite number");
  }
  return v;
}

}  // namespace

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  return "a map";
}

YamlMap::YamlMap(const YAML::Node& node, std::string path) : node_(node), path_(std::move(path)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    throw InputError("'" + (path_.empty() ? std::string("<top level>") : path_) + "' is " +
                     describe(node_) + ", expected a map of keys");
  }
}

std::string YamlMap::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlMap::fail(const std::string& key, const std::string& what) const {
  throw InputError("config key '" + key_path(key) + "': " + what);
}

void YamlMap::fail_missing(const std::string& key, const std::string& what) const {
  fail(key, missing(what));
}

bool YamlMap::has(const std::string& key) {
  asked_.insert(key);
  if (!node_.IsMap()) return false;
  // A key given without a value (`dt:`) counts as present, so it is reported as having the
  // wrong type rather than silently taking the default.
  const bool present = static_cast<bool>(node_[key]);
  if (present) used_.insert(key);
  return present;
}

void YamlMap::will_read(const std::vector<std::string>& keys) {
  for (const auto& k : keys) has(k);
}

std::string YamlMap::missing(const std::string& what) const {
  // A required key is often missing because it was misspelt: name the keys nobody used yet.
  std::string unused;
  if (node_.IsMap()) {
    for (const auto& kv : node_) {
      const std::string k = kv.first.Scalar();
      if (!used_.count(k)) unused += (unused.empty() ? "" : ", ") + ("'" + k + "'");
    }
  }
  std::string msg = "missing (required), expected " + what;
  if (!unused.empty()) msg += "; unrecognised keys here: " + unused;
  return msg;
}

YAML::Node YamlMap::require(const std::string& key) {
  if (!has(key)) fail(key, missing("a value"));
  return node_[key];
}

YAML::Node YamlMap::raw(const std::string& key) {
  if (!has(key)) return YAML::Node();
  return node_[key];
}

double YamlMap::number(const std::string& key, std::optional<double> fallback) {
  if (!has(key)) {
    if (fallback) return *fallback;
    fail(key, missing("a number"));
  }
  return finite_number(node_[key], key_path(key));
}

double YamlMap::positive(const std::string& key, std::optional<double> fallback) {
  const double v = number(key, fallback);
  if (!(v > 0.0)) {
    std::ostringstream s;
    s << "is " << v << ", expected a positive number";
    fail(key, s.str());
  }
  return v;
}

double YamlMap::non_negative(const std::string& key, std::optional<double> fallback) {
  const double v = number(key, fallback);
  if (!(v >= 0.0)) {
    std::ostringstream s;
    s << "is " << v << ", expected a number >= 0";
    fail(key, s.str());
  }
  return v;
}

double YamlMap::number_in(const std::string& key, double lo, double hi,
                          std::optional<double> fallback) {
  const double v = number(key, fallback);
  if (!(v >= lo && v <= hi)) {
    std::ostringstream s;
    s << "is " << v << ", expected a number in [" << lo << ", " << hi << "]";
    fail(key, s.str());
  }
  return v;
}

std::int64_t YamlMap::integer(const std::string& key, std::optional<std::int64_t> fallback) {
  if (!has(key)) {
    if (fallback) return *fallback;
    fail(key, missing("an integer"));
  }
  const YAML::Node n = node_[key];
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    return n.as<std::int64_t>();
  } catch (const YAML::Exception&) {
    fail(key, "is " + describe(n) + ", expected an integer");
  }
}

std::int64_t YamlMap::integer_in(const std::string& key, std::int64_t lo, std::int64_t hi,
                                 std::optional<std::int64_t> fallback) {
  const std::int64_t v = integer(key, fallback);
  if (v < lo || v > hi) {
    fail(key, "is " + std::to_string(v) + ", expected an integer in [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
  }
  return v;
}

bool YamlMap::boolean(const std::string& key, std::optional<bool> fallback) {
  if (!has(key)) {
    if (fallback) return *fallback;
    fail(key, missing("true or false"));
  }
  const YAML::Node n = node_[key];
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "is " + describe(n) + ", expected true or false");
  }
}

std::string YamlMap::text(const std::string& key, std::optional<std::string> fallback) {
  if (!has(key)) {
    if (fallback) return *fallback;
    fail(key, missing("a string"));
  }
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) fail(key, "is " + describe(n) + ", expected a string");
  return n.Scalar();
}

std::string YamlMap::choice(const std::string& key, const std::vector<std::string>& allowed,
                            std::optional<std::string> fallback) {
  const std::string v = text(key, fallback);
  for (const auto& a : allowed) {
    if (a == v) return v;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "is '" + v + "', expected one of: " + list);
}

std::vector<double> YamlMap::numbers(const std::string& key, std::size_t expected_size) {
  const YAML::Node n = require(key);
  if (!n.IsSequence() || n.size() != expected_size) {
    fail(key, "is " + describe(n) + ", expected a list of " + std::to_string(expected_size) +
                  " numbers");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    try {
      if (!n[i].IsScalar()) throw YAML::Exception(YAML::Mark(), "");
      v = n[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "element " + std::to_string(i) + " is " + describe(n[i]) + ", expected a number");
    }
    if (!std::isfinite(v)) {
      fail(key,
           "element " + std::to_string(i) + " is " + describe(n[i]) + ", expected a finite number");
    }
    out.push_back(v);
  }
  return out;
}

std::vector<double> YamlMap::positive_numbers(const std::string& key) {
  const std::string want = "a non-empty list of positive numbers";
  if (!has(key)) fail(key, missing(want));
  const YAML::Node n = node_[key];
  if (!n.IsSequence() || n.size() == 0) {
    fail(key, "is " + (n.IsSequence() ? std::string("an empty list") : describe(n)) +
                  ", expected " + want);
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string element = key_path(key) + "[" + std::to_string(i) + "]";
    const double v = finite_number(n[i], element);
    if (!(v > 0.0)) {
      std::ostringstream s;
      s << "config key '" << element << "': is " << v << ", expected a positive number";
      throw InputError(s.str());
    }
    out.push_back(v);
  }
  return out;
}

Vec3 YamlMap::vec3(const std::string& key, std::optional<Vec3> fallback) {
  if (!has(key)) {
    if (fallback) return *fallback;
    fail(key, missing("[x, y, z]"));
  }
  const auto v = numbers(key, 3);
  return Vec3(v[0], v[1], v[2]);
}

YamlMap YamlMap::map(const std::string& key) {
  if (!has(key)) return YamlMap(YAML::Node(), key_path(key));
  return YamlMap(node_[key], key_path(key));
}

YamlMap YamlMap::required_map(const std::string& key) {
  if (!has(key)) fail(key, missing("a map of keys"));
  return YamlMap(node_[key], key_path(key));
}

void YamlMap::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!used_.count(k)) {
      std::string known;
      for (const auto& a : asked_) known += (known.empty() ? "" : ", ") + a;
      throw InputError("config key '" + key_path(k) + "' is not a known key here" +
                       (known.empty() ? std::string() : ", expected one of: " + known));
    }
  }
}

YAML::Node load_config_file(const std::string& path) {
  return load_one_yaml_document(io::read_input_text(path, "config file", io::kMaxConfigBytes),
                                "config file '" + path + "'");
}

}  // namespace vibro::config
