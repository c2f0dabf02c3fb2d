#pragma once
// Reading an input file (config, CSV, sidecar) and parsing one YAML document from it, strictly:
// only a regular file of bounded size is read (a device like /dev/urandom or a FIFO would never
// end), the text must hold exactly one YAML document, and no map may repeat a key (yaml-cpp keeps
// both and a lookup silently takes the first). Header-only, so that both vibro_dem and
// vibro_twoblock (which does not link the I/O library) use the same rules.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace vibro::io {

// 256 MiB: a particles CSV of a million grains is ~200 MB; anything larger is not an input.
inline constexpr std::uint64_t kMaxInputBytes = 256ull << 20;

// The whole text of `path`; InputError naming `what` and the path if it is missing, a directory
// or device (/dev/urandom would never end), larger than kMaxInputBytes, or unreadable. A pipe
// (`vibro dem <(...)`) is read to its end; a FIFO nobody writes to reads as empty instead of
// blocking in open().
inline std::string read_input_text(const std::string& path, const std::string& what) {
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
    throw InputError(what + " '" + path + "' is not a regular file (a directory or device), "
                     "expected a text file");
  }
  if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > kMaxInputBytes) {
    throw InputError(what + " '" + path + "' is " + std::to_string(st.st_size) +
                     " bytes, expected at most " + std::to_string(kMaxInputBytes));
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
    if (text.size() > kMaxInputBytes) {
      throw InputError(what + " '" + path + "' holds more than " +
                       std::to_string(kMaxInputBytes) + " bytes, expected a text file");
    }
  }
  return text;
}

namespace detail {
inline std::string yaml_where(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return "";
  return " (line " + std::to_string(m.line + 1) + ")";
}

inline void reject_duplicate_keys(const YAML::Node& n, const std::string& what,
                                  const std::string& path, int depth) {
  if (depth > 64) throw InputError(what + ": nested deeper than 64 levels at '" + path + "'");
  if (n.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("<non-scalar>");
      const std::string here = path.empty() ? key : path + "." + key;
      if (!kv.first.IsScalar()) {
        throw InputError(what + ": key '" + here + "'" + yaml_where(kv.first) +
                         " is not a plain name, expected text keys");
      }
      if (!seen.insert(key).second) {
        throw InputError(what + ": key '" + here + "' is given twice" + yaml_where(kv.first) +
                         ", expected each key once");
      }
      reject_duplicate_keys(kv.second, what, here, depth + 1);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      reject_duplicate_keys(n[i], what, path + "[" + std::to_string(i) + "]", depth + 1);
    }
  }
}
}  // namespace detail

// Parses `text` as exactly one YAML document without repeated keys; InputError naming `what`.
inline YAML::Node load_one_yaml_document(const std::string& text, const std::string& what) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw InputError(what + " is not valid YAML: " + e.what());
  }
  if (docs.size() > 1) {
    throw InputError(what + " holds " + std::to_string(docs.size()) +
                     " YAML documents (separated by '---'), expected one");
  }
  YAML::Node root = docs.empty() ? YAML::Node() : docs.front();
  detail::reject_duplicate_keys(root, what, "", 0);
  return root;
}

}  // namespace vibro::io
