#pragma once
// The inputs a run is pinned to by content (issue 24.5): the SHA-256 of the config text, of the
// packing CSV and its sidecar (scene.packing) and of the particles file (scene.particles_file).
// Stored in the checkpoint's run state and in /provenance (config_sha256, packing_sha256,
// packing_sidecar_sha256, particles_sha256); a resume whose input changed is refused.
#include <string>
#include <vector>

#include "config/dem_config.hpp"

namespace vibro::run {

struct InputDigest {
  std::string attribute;  // the /provenance attribute: config_sha256, packing_sha256, ...
  std::string path;       // the file (empty for the config text, which the run holds itself)
  std::string sha256;     // lower-case hex
};

// The digests of this run's inputs, read now; InputError naming a file that cannot be read.
std::vector<InputDigest> input_digests(const config::DemConfig& config);

// InputError (exit 2) naming the file, both digests and the checkpoint if an input the
// checkpoint was written with differs now, or one is missing or new.
void require_same_inputs(const std::vector<InputDigest>& saved, const std::vector<InputDigest>& now,
                         const std::string& ckpt_path);

}  // namespace vibro::run
