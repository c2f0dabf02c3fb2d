#pragma once
// Parsing one YAML document strictly: the text must hold exactly one YAML document, and no map
// may repeat a key (yaml-cpp keeps both and a lookup silently takes the first). The file itself
// is read by io/input_file.hpp. Header-only, shared by vibro_dem and vibro_twoblock.
#include <yaml-cpp/yaml.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "io/input_file.hpp"

namespace vibro::config {

namespace detail {
inline std::string yaml_where(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return "";
  return " (line " + std::to_string(m.line + 1) + ")";
}

inline void reject_duplicate_keys(const YAML::Node& n, const std::string& what,
                                  const std::string& path, int depth) {
  if (depth > 64) throw InputError(what + ": nested deeper than 64 levels at '" + path + "'");
  if (n.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("<non-scalar>");
      const std::string here = path.empty() ? key : path + "." + key;
      if (!kv.first.IsScalar()) {
        throw InputError(what + ": key '" + here + "'" + yaml_where(kv.first) +
                         " is not a plain name, expected text keys");
      }
      if (!seen.insert(key).second) {
        throw InputError(what + ": key '" + here + "' is given twice" + yaml_where(kv.first) +
                         ", expected each key once");
      }
      reject_duplicate_keys(kv.second, what, here, depth + 1);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      reject_duplicate_keys(n[i], what, path + "[" + std::to_string(i) + "]", depth + 1);
    }
  }
}
}  // namespace detail

// Parses `text` as exactly one YAML document without repeated keys; InputError naming `what`.
inline YAML::Node load_one_yaml_document(const std::string& text, const std::string& what) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw InputError(what + " is not valid YAML: " + e.what());
  }
  if (docs.size() > 1) {
    throw InputError(what + " holds " + std::to_string(docs.size()) +
                     " YAML documents (separated by '---'), expected one");
  }
  YAML::Node root = docs.empty() ? YAML::Node() : docs.front();
  detail::reject_duplicate_keys(root, what, "", 0);
  return root;
}

}  // namespace vibro::config
