#pragma once
// Reading an input file (config, CSV, sidecar) strictly: only a regular file (or a pipe) of
// bounded size is read; a device like /dev/urandom or a FIFO would never end. Header-only, so
// that vibro_dem and vibro_twoblock share the same rules without a library between them.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>

#include "core/errors.hpp"

namespace vibro::io {

// 256 MiB: a particles CSV of a million grains is ~200 MB; anything larger is not an input.
inline constexpr std::uint64_t kMaxInputBytes = 256ull << 20;
// 4 MiB: a YAML config (or packing sidecar) is a few kB; a 150 MB one grew yaml-cpp's node tree
// to 6.7 GB before any key was checked.
inline constexpr std::uint64_t kMaxConfigBytes = 4ull << 20;

// The whole text of `path`; InputError naming `what` and the path if it is missing, a directory
// or device (/dev/urandom would never end), larger than `max_bytes` (its size and the limit
// named), or unreadable. A pipe (`vibro dem <(...)`) is read to its end; a FIFO nobody writes to
// reads as empty instead of blocking in open().
inline std::string read_input_text(const std::string& path, const std::string& what,
                                   std::uint64_t max_bytes = kMaxInputBytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    throw InputError(what + " '" + path + "' cannot be opened: " + std::strerror(errno));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    throw InputError(what + " '" + path + "' cannot be examined: " + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode)) {
    throw InputError(what + " '" + path +
                     "' is not a regular file (a directory or device), "
                     "expected a text file");
  }
  if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    throw InputError(what + " '" + path + "' is " + std::to_string(st.st_size) +
                     " bytes, expected at most " + std::to_string(max_bytes) +
                     " (the limit for a " + what + ")");
  }
  // Blocking reads from here: a pipe's writer may not have written yet.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::string text;
  char buf[65536];
  while (true) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(what + " '" + path + "' could not be read: " + std::strerror(errno));
    }
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) {
      throw InputError(what + " '" + path + "' holds more than " + std::to_string(max_bytes) +
                       " bytes, expected at most that for a " + what);
    }
  }
  return text;
}

}  // namespace vibro::io
