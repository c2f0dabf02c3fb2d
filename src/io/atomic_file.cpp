#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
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
  check_output_is_regular_file(path, "output path");
}

namespace {
// What a non-regular file is, for messages.
std::string file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// A path's normal form for comparison: absolute and with links resolved where the file system
// allows, else (a working directory deeper than PATH_MAX: getcwd and realpath fail) the
// lexically normal form of the name as given. Never empty for a non-empty name, so two different
// names that cannot be resolved are not "the same" (they were: both normalised to "").
fs::path normal_form(const std::string& name) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(name, ec);
  if (!ec) {
    fs::path resolved = fs::weakly_canonical(absolute, ec);
    if (!ec && !resolved.empty()) return resolved;
    return absolute.lexically_normal();
  }
  return fs::path(name).lexically_normal();
}

// The same file, or (not yet existing) the same normalised path.
bool same_path(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool eq = fs::equivalent(a, b, ec);
    if (!ec) return eq;
  }
  return normal_form(a) == normal_form(b);
}
}  // namespace

void check_output_is_regular_file(const std::string& path, const std::string& what) {
  if (path.empty()) return;
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0) return;  // a new name
  struct stat target = link;
  const bool is_link = S_ISLNK(link.st_mode);
  if (is_link && ::stat(path.c_str(), &target) != 0) return;  // a dangling link: replaced
  if (S_ISREG(target.st_mode)) return;
  throw InputError(what + " '" + path + "' exists and is " +
                   (is_link ? "a link to " : std::string()) + file_kind(target.st_mode) +
                   ", expected a regular file or a new name (it would be replaced by a regular "
                   "file; nothing was written)");
}

bool check_own_file_if_present(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return false;
    throw InputError(what + " '" + path + "' cannot be examined (" + std::strerror(errno) + ")");
  }
  if (S_ISREG(st.st_mode)) return true;
  std::string kind = file_kind(st.st_mode);
  if (S_ISLNK(st.st_mode)) {
    std::string target(4096, '\0');
    const ssize_t n = ::readlink(path.c_str(), target.data(), target.size());
    kind = "a symbolic link";
    if (n >= 0) kind += " (to '" + target.substr(0, static_cast<std::size_t>(n)) + "')";
  }
  throw InputError(what + " '" + path + "' is " + kind +
                   ", expected a regular file written by vibro (remove it; nothing was read or "
                   "written)");
}

void check_names_apart(const std::vector<NamedFile>& outputs,
                       const std::vector<NamedFile>& inputs) {
  auto names = [](const NamedFile& f) {
    std::vector<std::string> all{f.path};
    all.insert(all.end(), f.temporaries.begin(), f.temporaries.end());
    return all;
  };
  // "--out 'a'" or "the temporary name 'a.ckpt' of --out 'a'".
  auto describe = [](const NamedFile& f, const std::string& name, bool object) {
    const std::string primary = f.what + " '" + f.path + "'";
    if (name != f.path) return "the temporary name '" + name + "' of " + primary;
    return object ? "the " + primary : primary;
  };
  auto refuse = [&describe](const NamedFile& a, const std::string& a_name, const NamedFile& b,
                            const std::string& b_name) {
    // The name as given first: "--final-state 'x.ckpt' is the temporary name 'x.ckpt' of ..."
    const bool swap = a_name != a.path && b_name == b.path;
    throw InputError((swap ? describe(b, b_name, false) : describe(a, a_name, false)) + " is " +
                     (swap ? describe(a, a_name, true) : describe(b, b_name, true)) +
                     ", expected different files so that nothing is overwritten (nothing was "
                     "written)");
  };
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedFile& out = outputs[i];
    if (out.path.empty()) continue;
    for (const std::string& name : names(out)) {
      for (const NamedFile& in : inputs) {
        if (!in.path.empty() && same_path(name, in.path)) refuse(out, name, in, in.path);
      }
      for (std::size_t j = i + 1; j < outputs.size(); ++j) {
        if (outputs[j].path.empty()) continue;
        for (const std::string& other : names(outputs[j])) {
          if (same_path(name, other)) refuse(out, name, outputs[j], other);
        }
      }
    }
  }
}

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

void claim_partial_file(const std::string& path) {
  // unlink(2) removes a link itself, never its target; a directory is not ours to remove.
  if (::unlink(path.c_str()) != 0 && errno != ENOENT) {
    throw RuntimeFailure("cannot create '" + path + "': the name is taken and cannot be removed (" +
                         std::strerror(errno) + ")");
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) {
    throw RuntimeFailure("cannot create '" + path + "' exclusively: " + std::strerror(errno) +
                         (errno == EEXIST ? " (another process made it just now)" : ""));
  }
  ::close(fd);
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
