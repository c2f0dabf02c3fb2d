#include "run/input_digests.hpp"

#include <filesystem>

#include "core/errors.hpp"
#include "io/sha256.hpp"
#include "scenes/rheometer_packing.hpp"

namespace vibro::run {

namespace {

// Only a regular file is read for its digest: a missing file, a device (/dev/urandom never ends)
// or a pipe (reading it would consume it) is left to the file's own reader, which refuses what it
// cannot read with its own message.
void add_file(std::vector<InputDigest>& d, const std::string& attribute, const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return;
  d.push_back({attribute, path, io::sha256_hex_of_file(path)});
}

}  // namespace

std::vector<InputDigest> input_digests(const config::DemConfig& config) {
  std::vector<InputDigest> d;
  d.push_back({"config_sha256", "", io::sha256_hex(config.yaml_text)});
  if (config.kind == config::SceneKind::kRheometer && !config.rheo.packing_path.empty()) {
    add_file(d, "packing_sha256", config.rheo.packing_path);
    add_file(d, "packing_sidecar_sha256", scenes::packing_sidecar_path(config.rheo.packing_path));
  }
  if (config.kind == config::SceneKind::kParticles && !config.particles_path.empty()) {
    add_file(d, "particles_sha256", config.particles_path);
  }
  return d;
}

void require_same_inputs(const std::vector<InputDigest>& saved, const std::vector<InputDigest>& now,
                         const std::string& ckpt_path) {
  auto name = [](const InputDigest& d) {
    return d.path.empty() ? std::string("the config text") : "'" + d.path + "'";
  };
  for (const InputDigest& s : saved) {
    const InputDigest* here = nullptr;
    for (const InputDigest& n : now) {
      if (n.attribute == s.attribute) here = &n;
    }
    if (here == nullptr || here->sha256 != s.sha256) {
      throw InputError("checkpoint '" + ckpt_path + "' was written for another run: " + name(s) +
                       " has changed since (" + s.attribute + " " + s.sha256 +
                       " in the checkpoint, " + (here ? here->sha256 : std::string("absent")) +
                       " now); restore the file or start afresh without --resume");
    }
  }
  for (const InputDigest& n : now) {
    bool known = false;
    for (const InputDigest& s : saved) known = known || s.attribute == n.attribute;
    if (!known) {
      throw InputError("checkpoint '" + ckpt_path + "' was written for another run: it has no " +
                       n.attribute + " for " + name(n) + "; start afresh without --resume");
    }
  }
}

}  // namespace vibro::run
