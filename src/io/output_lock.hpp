#pragma once
// One writer per output: `vibro dem --out RUN.h5` (its partial, spool and checkpoint included),
// `twoblock --out`, `dump --out`, ... hold an exclusive flock(2) on `NAME.lock` for as long as
// they write NAME. A second vibro on the same output is refused at once (InputError, exit 2:
// "another vibro is writing NAME") instead of deleting the first one's spool or partial file.
// The kernel drops the lock when the process ends, however it ends, so a lock file left by a
// killed run never blocks the next one; a run that ends normally removes it.
#include <string>

namespace vibro::io {

// The lock file of an output.
std::string lock_path_for(const std::string& output);

class OutputLock {
 public:
  // Opens `lock_path_for(output)` (created if missing; never through a symlink, never a FIFO or
  // device) and locks it without waiting. InputError naming `what` and the output if another
  // process holds it ("another vibro is writing NAME") or if the lock file cannot be made.
  OutputLock(const std::string& output, const std::string& what);
  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&&) = delete;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  // Removes the lock file (still holding the lock, so no other process can hold a lock on a
  // file that has lost its name) and releases it.
  ~OutputLock();

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace vibro::io
