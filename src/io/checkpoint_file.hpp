#pragma once
// Checkpoint files: the CheckpointState of a run in a small binary format (native doubles, so
// the restart is bit for bit), tagged with a hash of the run's configuration text and closed by
// a checksum. Written as `<path>.partial` and renamed when complete, so a run killed at any
// moment leaves either the previous valid checkpoint or the new one, never a truncated file.
#include <cstdint>
#include <string>
#include <vector>

#include "state/checkpoint_state.hpp"

namespace vibro::io {

// FNV-1a, 64 bit: a cheap fingerprint of the configuration text.
std::uint64_t fingerprint(const std::string& text);

// `attachment`: opaque bytes of the caller (the DEM run's own state: output counts,
// accumulators), covered by the same checksum and written in the same atomic rename.
void write_checkpoint(const std::string& path, const CheckpointState& state,
                      std::uint64_t config_fingerprint,
                      const std::vector<unsigned char>& attachment = {});

// A checkpoint as stored, checked for magic, length and checksum only (InputError naming the
// file otherwise), so that the caller can say precisely how a foreign one differs.
struct CheckpointFile {
  std::uint64_t config_fingerprint = 0;
  CheckpointState state;
  std::vector<unsigned char> attachment;
};
CheckpointFile read_checkpoint_file(const std::string& path);

// Throws InputError naming the file for a missing, truncated, corrupt or foreign checkpoint
// (magic, checksum, or a configuration fingerprint other than `expected_fingerprint`).
CheckpointState read_checkpoint(const std::string& path, std::uint64_t expected_fingerprint);

}  // namespace vibro::io
