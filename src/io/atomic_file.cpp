#include "io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/errors.hpp"

namespace vibro::io {

namespace fs = std::filesystem;

void check_output_path_writable(const std::string& path) {
  if (path.empty()) throw InputError("output path is empty");
  const fs::path file(path);
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const std::string prefix = "output path '" + path + "': ";
  std::error_code ec;
  const fs::file_status dir_status = fs::status(dir, ec);
  if (!fs::exists(dir_status)) {
    throw InputError(prefix + "directory '" + dir.string() + "' does not exist");
  }
  if (!fs::is_directory(dir_status)) {
    throw InputError(prefix + "'" + dir.string() + "' is not a directory");
  }
  // Write permission to create the file, search permission to reach it.
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw InputError(prefix + "directory '" + dir.string() + "' is not writable");
  }
  // access() reads the permission bits, which root bypasses; a read-only or special file system
  // (sysfs, procfs) refuses only the creation itself. So create a probe file and remove it, or
  // the refusal would come after the work (twoblock computed, then failed with exit 1).
  std::string probe = (dir / ".vibro-write-probe-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) {
    throw InputError(prefix + "directory '" + dir.string() + "' is not writable (" +
                     std::strerror(errno) + ")");
  }
  ::close(fd);
  ::unlink(probe.c_str());
  if (!file.has_filename() || fs::is_directory(file, ec)) {
    throw InputError(prefix + "is a directory, expected a file name");
  }
}

namespace {
// The same file, or (not yet existing) the same normalised path.
bool same_path(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool eq = fs::equivalent(a, b, ec);
    if (!ec) return eq;
  }
  const fs::path na = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path nb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return na == nb;
}
}  // namespace

void check_output_is_not_input(const std::string& output, const std::string& output_what,
                               const std::string& input, const std::string& input_what) {
  if (output.empty() || input.empty()) return;
  for (const std::string& written : {output, partial_path_for(output)}) {
    if (same_path(written, input)) {
      throw InputError(output_what + " '" + output + "' is the " + input_what + " '" + input +
                       "' (or its temporary name), expected a different file so that nothing is "
                       "overwritten (nothing was written)");
    }
  }
}

std::string partial_path_for(const std::string& final_path) { return final_path + ".partial"; }

namespace {
std::string& injected_rename_failure() {
  static std::string name;
  return name;
}
bool rename_failure_injected(const std::string& final_path) {
  const std::string& name = injected_rename_failure();
  return !name.empty() && fs::path(final_path).filename() == name;
}
}  // namespace

void inject_rename_failure_for(const std::string& file_name) {
  injected_rename_failure() = file_name;
}

void commit_partial(const std::string& partial_path, const std::string& final_path) {
  if (rename_failure_injected(final_path)) {
    throw RuntimeFailure("cannot rename '" + partial_path + "' to '" + final_path +
                         "': failure injected by --test-fail-rename");
  }
  // No fsync: the contract is about failed runs, not power loss, and syncing a multi-GB
  // trajectory would cost seconds per run. rename(2) also moves a directory onto an empty one.
  if (std::rename(partial_path.c_str(), final_path.c_str()) != 0) {
    throw RuntimeFailure("cannot rename '" + partial_path + "' to '" + final_path +
                         "': " + std::strerror(errno));
  }
}

PartialFileGuard::PartialFileGuard(PartialFileGuard&& other) noexcept
    : path_(std::move(other.path_)), armed_(other.armed_) {
  other.armed_ = false;
}

PartialFileGuard::~PartialFileGuard() {
  if (armed_) {
    std::error_code ignored;  // a destructor cannot report; a missing file is fine anyway
    fs::remove(path_, ignored);
  }
}

AtomicOutputFile::AtomicOutputFile(const std::string& path)
    : path_((check_output_path_writable(path), path)), guard_(partial_path_for(path)) {
  stream_.open(guard_.path(), std::ios::out | std::ios::trunc | std::ios::binary);
  if (!stream_) {
    throw RuntimeFailure("cannot create '" + guard_.path() + "': " + std::strerror(errno));
  }
}

AtomicOutputFile::~AtomicOutputFile() {
  // The stream must be closed before the guard removes the file it writes to.
  if (stream_.is_open()) stream_.close();
}

void AtomicOutputFile::finish_writing() {
  if (finished_) return;
  stream_.flush();
  const bool written = static_cast<bool>(stream_);
  stream_.close();
  finished_ = true;
  if (!written || stream_.fail()) {
    throw RuntimeFailure("writing '" + guard_.path() + "' failed (disk full or file too large?)");
  }
}

void AtomicOutputFile::commit() {
  if (committed_) throw RuntimeFailure("output '" + path_ + "' committed twice");
  finish_writing();
  commit_partial(guard_.path(), path_);
  guard_.release();
  committed_ = true;
}

}  // namespace vibro::io
