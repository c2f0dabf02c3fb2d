#include "io/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "core/errors.hpp"

namespace vibro::io {

std::string lock_path_for(const std::string& output) { return output + ".lock"; }

namespace {
// The lock file at `path`, opened and locked; -1 (and nothing held) if the name no longer
// points to the file that was locked (its holder removed it while we waited on it): try again.
int open_and_lock(const std::string& path, const std::string& output, const std::string& what) {
  // O_NOFOLLOW: a planted symlink is refused, not followed; O_NONBLOCK: a FIFO there cannot
  // block open(); the file type is checked below.
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0666);
  const std::string prefix = what + " '" + output + "': ";
  if (fd < 0) {
    throw InputError(prefix + "cannot create its lock file '" + path +
                     "': " + std::strerror(errno) + " (a link or an unwritable name there?)");
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(prefix + "its lock file '" + path +
                     "' is not a regular file, expected a regular file or no file");
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK) {
      throw InputError("another vibro is writing " + output + " (" + what + "; its lock '" + path +
                       "' is held), expected one writer per output: wait for it or choose "
                       "another name (nothing was written)");
    }
    throw InputError(prefix + "cannot lock '" + path + "': " + std::strerror(err));
  }
  struct stat now {};
  if (::lstat(path.c_str(), &now) != 0 || now.st_ino != st.st_ino || now.st_dev != st.st_dev) {
    ::close(fd);
    return -1;
  }
  return fd;
}
}  // namespace

OutputLock::OutputLock(const std::string& output, const std::string& what)
    : path_(lock_path_for(output)) {
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt)
    fd_ = open_and_lock(path_, output, what);
  if (fd_ < 0) {
    throw InputError("another vibro is writing " + output + " (" + what + "; its lock '" + path_ +
                     "' keeps changing), expected one writer per output");
  }
}

OutputLock::OutputLock(OutputLock&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)) {}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace vibro::io
