#include "io/output_spool.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <type_traits>
#include <utility>

#include "core/errors.hpp"

namespace vibro::io {

namespace {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ULL;
constexpr std::uint64_t kFnvPrime = 1099511628211ULL;
constexpr std::size_t kBufferBytes = 1 << 20;

std::uint64_t fnv1a(const unsigned char* data, std::size_t n, std::uint64_t h) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= data[i];
    h *= kFnvPrime;
  }
  return h;
}

enum Tag : unsigned char { kObservable = 'O', kFrame = 'F', kSnapshot = 'S' };

// Sequential reads of a spool; every shortfall is a malformed file.
class SpoolReader {
 public:
  explicit SpoolReader(const std::string& path)
      : path_(path), file_(std::fopen(path.c_str(), "rb")) {
    if (!file_) throw InputError("output spool '" + path + "' cannot be opened");
  }
  ~SpoolReader() { std::fclose(file_); }
  SpoolReader(const SpoolReader&) = delete;
  SpoolReader& operator=(const SpoolReader&) = delete;

  // False at a clean end of file (before a record's tag).
  bool tag(unsigned char& t) { return std::fread(&t, 1, 1, file_) == 1; }
  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    bytes(&v, sizeof v);
    return v;
  }
  void bytes(void* out, std::size_t n) {
    if (n > 0 && std::fread(out, 1, n, file_) != n) fail("a record is truncated");
  }
  std::string string() {
    const auto n = pod<std::uint32_t>();
    if (n > 4096) fail("a name is implausibly long");
    std::string s(n, '\0');
    bytes(s.data(), n);
    return s;
  }
  std::vector<Vec3> vec3s(std::uint64_t n) {
    if (n > (1ULL << 32)) fail("an array is implausibly long");
    std::vector<Vec3> a(n);
    static_assert(sizeof(Vec3) == 3 * sizeof(double));
    bytes(a.data(), n * sizeof(Vec3));
    return a;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("output spool '" + path_ + "' is corrupt: " + what);
  }

 private:
  std::string path_;
  std::FILE* file_;
};

}  // namespace

OutputSpool::OutputSpool(std::string path, std::FILE* file, std::uint64_t length,
                         std::uint64_t hash)
    : path_(std::move(path)), file_(file), length_(length), hash_(hash) {
  buffer_.reserve(kBufferBytes);
}

OutputSpool::OutputSpool(OutputSpool&& other) noexcept
    : path_(std::move(other.path_)),
      file_(std::exchange(other.file_, nullptr)),
      buffer_(std::move(other.buffer_)),
      length_(other.length_),
      hash_(other.hash_) {}

OutputSpool::~OutputSpool() {
  // Unflushed records are dropped on purpose: the last checkpoint does not cover them.
  if (file_) std::fclose(file_);
}

namespace {
// The spool as a stdio stream, opened without following a link at its name (a symlink planted
// at RUN.h5.spool must not redirect the run's output): `flags` are open(2)'s.
std::FILE* open_spool(const std::string& path, int flags, const char* mode) {
  const int fd = ::open(path.c_str(), flags | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) return nullptr;
  std::FILE* f = ::fdopen(fd, mode);
  if (!f) ::close(fd);
  return f;
}
}  // namespace

OutputSpool OutputSpool::create(const std::string& path) {
  // Whatever is at the name (a stale spool, a link) is unlinked, then the spool made exclusively.
  if (::unlink(path.c_str()) != 0 && errno != ENOENT) {
    throw RuntimeFailure("cannot create output spool '" + path + "': " + std::strerror(errno));
  }
  std::FILE* f = open_spool(path, O_WRONLY | O_CREAT | O_EXCL | O_TRUNC, "wb");
  if (!f)
    throw RuntimeFailure("cannot create output spool '" + path + "': " + std::strerror(errno));
  return OutputSpool(path, f, 0, kFnvOffset);
}

OutputSpool OutputSpool::resume(const std::string& path, std::uint64_t length, std::uint64_t hash) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) {
    throw InputError("output spool '" + path + "' (the run's output up to its checkpoint) is " +
                     "missing or unreadable");
  }
  if (size < length) {
    throw InputError("output spool '" + path + "' has " + std::to_string(size) +
                     " bytes, the checkpoint records " + std::to_string(length) +
                     " (truncated or replaced)");
  }
  {
    SpoolReader reader(path);
    std::vector<unsigned char> chunk(kBufferBytes);
    std::uint64_t h = kFnvOffset, left = length;
    while (left > 0) {
      const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(left, chunk.size()));
      reader.bytes(chunk.data(), n);
      h = fnv1a(chunk.data(), n, h);
      left -= n;
    }
    if (h != hash) {
      throw InputError("output spool '" + path +
                       "' does not match its checkpoint (hash of its first " +
                       std::to_string(length) + " bytes differs: corrupt or from another run)");
    }
  }
  std::FILE* f = open_spool(path, O_WRONLY | O_APPEND, "ab");
  if (!f)
    throw RuntimeFailure("cannot reopen output spool '" + path + "': " + std::strerror(errno));
  if (::ftruncate(::fileno(f), static_cast<off_t>(length)) != 0) {
    const int err = errno;
    std::fclose(f);
    throw RuntimeFailure("cannot truncate output spool '" + path + "': " + std::strerror(err));
  }
  return OutputSpool(path, f, length, hash);
}

template <class T>
void OutputSpool::put(const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  const auto* p = reinterpret_cast<const unsigned char*>(&value);
  buffer_.insert(buffer_.end(), p, p + sizeof(T));
}

void OutputSpool::put_vec3s(const std::vector<Vec3>& a) {
  const auto* p = reinterpret_cast<const unsigned char*>(a.data());
  buffer_.insert(buffer_.end(), p, p + a.size() * sizeof(Vec3));
}

void OutputSpool::put_string(const std::string& s) {
  put(static_cast<std::uint32_t>(s.size()));
  buffer_.insert(buffer_.end(), s.begin(), s.end());
}

void OutputSpool::observable(const std::string& name, std::int64_t step, double time_s,
                             double value) {
  put(kObservable);
  put_string(name);
  put(step);
  put(time_s);
  put(value);
  if (buffer_.size() >= kBufferBytes) flush();
}

void OutputSpool::frame(std::int64_t step, double time_s, const std::vector<Vec3>& x,
                        const std::vector<Vec3>& v, const std::vector<Vec3>& omega) {
  put(kFrame);
  put(step);
  put(time_s);
  put(static_cast<std::uint64_t>(x.size()));
  put_vec3s(x);
  put_vec3s(v);
  put_vec3s(omega);
  if (buffer_.size() >= kBufferBytes) flush();
}

void OutputSpool::snapshot(std::int64_t step, double time_s, const std::vector<Vec3>& x,
                           const std::vector<Vec3>& v, const std::vector<Vec3>& omega,
                           const std::vector<SnapshotScalar>& scalars) {
  put(kSnapshot);
  put(step);
  put(time_s);
  put(static_cast<std::uint64_t>(x.size()));
  put_vec3s(x);
  put_vec3s(v);
  put_vec3s(omega);
  put(static_cast<std::uint32_t>(scalars.size()));
  for (const auto& s : scalars) {
    put_string(s.name);
    put_string(s.unit);
    put(s.value);
  }
  if (buffer_.size() >= kBufferBytes) flush();
}

void OutputSpool::flush() {
  if (!file_) throw RuntimeFailure("output spool '" + path_ + "' used after close()");
  if (!buffer_.empty()) {
    if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
      throw RuntimeFailure("cannot write output spool '" + path_ + "': " + std::strerror(errno));
    }
    hash_ = fnv1a(buffer_.data(), buffer_.size(), hash_);
    length_ += buffer_.size();
    buffer_.clear();
  }
  // To the kernel: a process killed later loses nothing written before this point.
  if (std::fflush(file_) != 0) {
    throw RuntimeFailure("cannot write output spool '" + path_ + "': " + std::strerror(errno));
  }
}

void OutputSpool::close() {
  flush();
  const int rc = std::fclose(std::exchange(file_, nullptr));
  if (rc != 0) throw RuntimeFailure("cannot close output spool '" + path_ + "'");
}

void replay_spool(const std::string& path, H5mdWriter& writer) {
  SpoolReader r(path);
  unsigned char tag = 0;
  while (r.tag(tag)) {
    if (tag == kObservable) {
      const std::string name = r.string();
      const auto step = r.pod<std::int64_t>();
      const auto t = r.pod<double>();
      writer.append_observable(name, step, t, r.pod<double>());
    } else if (tag == kFrame || tag == kSnapshot) {
      const auto step = r.pod<std::int64_t>();
      const auto t = r.pod<double>();
      const auto n = r.pod<std::uint64_t>();
      const auto x = r.vec3s(n), v = r.vec3s(n), w = r.vec3s(n);
      if (tag == kFrame) {
        writer.append_frame(step, t, x, v, w);
        continue;
      }
      const auto count = r.pod<std::uint32_t>();
      if (count > 1024) r.fail("implausible number of snapshot scalars");
      std::vector<SnapshotScalar> scalars(count);
      for (auto& s : scalars) {
        s.name = r.string();
        s.unit = r.string();
        s.value = r.pod<double>();
      }
      writer.append_snapshot(step, t, x, v, w, scalars);
    } else {
      r.fail("unknown record tag " + std::to_string(static_cast<int>(tag)));
    }
  }
}

}  // namespace vibro::io
