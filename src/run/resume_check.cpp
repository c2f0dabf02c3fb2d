#include "run/resume_check.hpp"

#include <sstream>

#include "core/errors.hpp"
#include "run/run_parameters.hpp"

namespace vibro::run {

void require_same_run(const RunState& saved, const config::DemConfig& config,
                      const std::string& ckpt_path) {
  const std::string prefix = "checkpoint '" + ckpt_path + "' was written for another run: ";
  const auto now = flat_parameters(config);
  std::string diffs;
  int shown = 0;
  auto add = [&](const std::string& key, const std::string& then, const std::string& here) {
    if (shown++ < 4) {
      diffs += (diffs.empty() ? "" : "; ") + key + " is " + then + " in the checkpoint, " + here +
               " in the config";
    }
  };
  for (const auto& [key, value] : saved.parameters) {
    const auto it = now.find(key);
    if (it == now.end()) {
      add(key, "'" + value + "'", "absent");
    } else if (it->second != value) {
      add(key, "'" + value + "'", "'" + it->second + "'");
    }
  }
  for (const auto& [key, value] : now) {
    if (!saved.parameters.count(key)) add(key, "absent", "'" + value + "'");
  }
  if (shown > 4) diffs += "; and " + std::to_string(shown - 4) + " more";
  if (!diffs.empty()) throw InputError(prefix + diffs);
  if (saved.yaml_text != config.yaml_text) {
    // Equal resolved values, different text (a comment, a default spelt out): the output's
    // /parameters/config_yaml would differ, so this is not the same run either.
    std::istringstream a(saved.yaml_text), b(config.yaml_text);
    std::string la, lb;
    int line = 0;
    while (true) {
      ++line;
      const bool ga = static_cast<bool>(std::getline(a, la));
      const bool gb = static_cast<bool>(std::getline(b, lb));
      if (!ga && !gb) break;
      if (!ga) la = "<end of file>";
      if (!gb) lb = "<end of file>";
      if (la != lb || !ga || !gb) break;
    }
    throw InputError(prefix + "the config text differs at line " + std::to_string(line) + ": '" +
                     la + "' in the checkpoint, '" + lb +
                     "' in the config (the resolved values agree, but the output records the "
                     "text; restore the text or start afresh without --resume)");
  }
  // The thread count may differ: a run gives the same bits for any count (the engine's force
  // sums have a fixed order, tests/unit/engine/simulation_threads_test.cpp), so a resume may use
  // another one.
}

}  // namespace vibro::run
