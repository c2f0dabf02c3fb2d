#pragma once
// SHA-256 digests (OpenSSL's libcrypto) of texts and files: the inputs a run is pinned to (config,
// packing, particles file) and the digest file written beside each run file (RUN.h5.sha256).
#include <string>

namespace vibro::io {

// Lower-case hex digest (64 characters) of `bytes`.
std::string sha256_hex(const std::string& bytes);
// Of the file's contents; InputError naming `path` if it cannot be read.
std::string sha256_hex_of_file(const std::string& path);

// The digest file beside a run file: `run_path + ".sha256"`, one line "HEX  NAME" (the format of
// sha256sum, NAME the run file's base name) so that `sha256sum -c` checks it too.
std::string digest_path_for(const std::string& run_path);
// Writes the digest file of `run_path` (which must be in place) atomically: a temporary in the same
// folder, renamed over the digest path. RuntimeFailure naming the path on a write error.
void write_digest_file(const std::string& run_path);

}  // namespace vibro::io
