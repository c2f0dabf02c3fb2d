#pragma once
// Atomic output files (docs/architecture.md, Command line: a failed run leaves no output).
// Everything is written to `<path>.partial`, which is renamed onto `<path>` only once complete;
// rename(2) within one directory is atomic, so readers see either no file or the whole file.
// The partial file is created exclusively and never through a link (claim_partial_file), so a
// symlink planted at `<path>.partial` cannot redirect the write.
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace vibro::io {

// Throws InputError before any work starts if `path` cannot be created: its directory is
// missing, is not a directory or is not writable, or `path` itself is a directory.
void check_output_path_writable(const std::string& path);

// Throws InputError (naming both) if writing `output` (or its .partial) would overwrite `input`:
// the same file by inode, or the same normalised path. Empty names are never equal.
void check_output_is_not_input(const std::string& output, const std::string& output_what,
                               const std::string& input, const std::string& input_what);

// Throws InputError naming `what` (the option, e.g. "--out") and the path if `path` exists and is
// not a regular file: a device node (/dev/null), a FIFO, a socket, a directory, or a link to one.
// Such an output would be replaced by a regular file at the final rename. A link to a regular
// file is accepted (the rename replaces the link, not its target). Empty paths are ignored.
void check_output_is_regular_file(const std::string& path, const std::string& what);

// For a file vibro wrote and reads back (on --resume: the checkpoint, the spool): InputError
// naming `what` and the path if something other than a regular file is at `path`: a FIFO (an
// open would block), a device, a socket, a directory, or a symbolic link, dangling or not (vibro
// never writes one, so one there was planted). lstat only: nothing is opened or followed.
// Returns whether a regular file is there (false: nothing is).
bool check_own_file_if_present(const std::string& path, const std::string& what);

// One file a command reads or writes, for check_names_apart: the name, what it is ("--out",
// "config file", "config key 'scene.save_packing'") and the other names it writes while working
// (its .partial, a checkpoint, a spool, a lock file).
struct NamedFile {
  std::string path;
  std::string what;
  std::vector<std::string> temporaries = {};
};

// Before anything is written: no output (nor any of its temporary names) may be an input, and no
// two outputs may share a name or a temporary name. InputError naming both and their keys;
// entries with an empty path are skipped.
void check_names_apart(const std::vector<NamedFile>& outputs, const std::vector<NamedFile>& inputs);

// The temporary name an output is written under until it is complete.
std::string partial_path_for(const std::string& final_path);

// Renames `partial_path` onto `final_path`, replacing any old file; RuntimeFailure on error.
void commit_partial(const std::string& partial_path, const std::string& final_path);
// Test hook (`--test-fail-rename NAME`, a hidden option of the commands): the final rename of
// every output whose file name is NAME fails, as a rename onto a path another process made a
// directory would. A file-size limit injects write failures; no limit can make rename(2) fail.
// Empty (the default): nothing is injected.
void inject_rename_failure_for(const std::string& file_name);

// Creates `path` as an empty regular file, exclusively (O_CREAT | O_EXCL | O_NOFOLLOW): whatever
// is at that name first (a stale partial of a killed run, a planted symlink, a FIFO) is unlinked,
// never followed or written through. RuntimeFailure naming the path if it cannot be created or
// if something reappears there between the unlink and the creation. The caller must hold the
// output's lock (io/output_lock.hpp) where another vibro might write the same name.
void claim_partial_file(const std::string& path);

// Creates `path` with claim_partial_file and removes it when destroyed unless release() was
// called: the cleanup half of an atomic write, so that an exception anywhere between creating the
// partial file and renaming it removes it. A writer then opens the claimed regular file (with
// truncation; it is empty) by name.
class PartialFileGuard {
 public:
  explicit PartialFileGuard(std::string path) : path_(std::move(path)) {
    claim_partial_file(path_);
  }
  PartialFileGuard(PartialFileGuard&& other) noexcept;
  PartialFileGuard& operator=(PartialFileGuard&&) = delete;
  PartialFileGuard(const PartialFileGuard&) = delete;
  PartialFileGuard& operator=(const PartialFileGuard&) = delete;
  ~PartialFileGuard();

  const std::string& path() const { return path_; }
  void release() { armed_ = false; }

 private:
  std::string path_;
  bool armed_ = true;
};

// A text output (CSV, YAML) written atomically:
//   AtomicOutputFile out(path);  out.stream() << ...;  out.commit();
// Without commit() (an exception, an early return) the destructor removes the partial file.
class AtomicOutputFile {
 public:
  // Checks the directory (InputError), then creates `path.partial` (claim_partial_file).
  explicit AtomicOutputFile(const std::string& path);
  AtomicOutputFile(AtomicOutputFile&&) noexcept = default;
  AtomicOutputFile& operator=(AtomicOutputFile&&) = delete;
  ~AtomicOutputFile();

  std::ofstream& stream() { return stream_; }
  const std::string& path() const { return path_; }
  const std::string& partial_path() const { return guard_.path(); }

  // Flushes and closes the stream; throws RuntimeFailure if any write failed (a full disk, a
  // file-size limit). The partial file stays until commit() or destruction.
  void finish_writing();
  // finish_writing() (if not done yet), then renames the partial file onto path(). Calling it
  // twice is an error.
  void commit();

 private:
  std::string path_;
  PartialFileGuard guard_;
  std::ofstream stream_;
  bool finished_ = false;
  bool committed_ = false;
};

}  // namespace vibro::io
