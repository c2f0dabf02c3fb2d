#pragma once
// Parsing one YAML document strictly: the text must hold exactly one YAML document, no map may
// repeat a key (yaml-cpp keeps both and a lookup silently takes the first), and no node may carry
// an anchor or be an alias (`&a`, `*a`: a 1 KB "billion laughs" document of nested aliases
// expands to ~10^9 nodes for every walk of the tree). The file itself is read (with a size limit)
// by io/input_file.hpp. Header-only, shared by vibro_dem and vibro_twoblock.
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <set>
#include <sstream>
#include <string>
#include <utility>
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

// A pass over the parser's events, linear in the text (nothing is expanded): throws InputError at
// the first anchor or alias, naming its line.
class AnchorRefusal : public YAML::EventHandler {
 public:
  explicit AnchorRefusal(std::string what) : what_(std::move(what)) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override { check(m, a); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { refuse(m, "an alias ('*name')"); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t a,
                const std::string&) override {
    check(m, a);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a,
                       YAML::EmitterStyle::value) override {
    check(m, a);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a,
                  YAML::EmitterStyle::value) override {
    check(m, a);
  }
  void OnMapEnd() override {}
  void OnAnchor(const YAML::Mark& m, const std::string&) override {
    refuse(m, "an anchor ('&name')");
  }

 private:
  void check(const YAML::Mark& m, YAML::anchor_t a) const {
    if (a != YAML::NullAnchor) refuse(m, "an anchor ('&name')");
  }
  [[noreturn]] void refuse(const YAML::Mark& m, const std::string& thing) const {
    throw InputError(what_ + ": line " + std::to_string(m.line + 1) + " holds " + thing +
                     ", expected plain YAML without anchors and aliases (write each value out)");
  }
  std::string what_;
};

inline void reject_anchors_and_aliases(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  AnchorRefusal handler(what);
  try {
    while (parser.HandleNextDocument(handler)) {
    }
  } catch (const YAML::Exception& e) {
    throw InputError(what + " is not valid YAML: " + e.what());
  }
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
  detail::reject_anchors_and_aliases(text, what);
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
