#pragma once
// Checkpoint files: the CheckpointState of a run in a small binary format (native doubles, so
// the restart is bit for bit), tagged with a hash of the run's configuration text and closed by
// a checksum. Written as `<path>.partial` and renamed when complete, so a run killed at any
// moment leaves either the previous valid checkpoint or the new one, never a truncated file.
#include <cstdint>
#include <string>

#include "engine/checkpoint_state.hpp"

namespace vibro::io {

// FNV-1a, 64 bit: a cheap fingerprint of the configuration text.
std::uint64_t fingerprint(const std::string& text);

void write_checkpoint(const std::string& path, const CheckpointState& state,
                      std::uint64_t config_fingerprint);

// Throws InputError naming the file for a missing, truncated, corrupt or foreign checkpoint
// (magic, checksum, or a configuration fingerprint other than `expected_fingerprint`).
CheckpointState read_checkpoint(const std::string& path, std::uint64_t expected_fingerprint);

}  // namespace vibro::io
