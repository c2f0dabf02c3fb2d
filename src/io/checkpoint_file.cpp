#include "io/checkpoint_file.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

namespace vibro::io {

namespace {

// Version 3: with the caller's attachment.
constexpr char kMagic[8] = {'V', 'I', 'B', 'R', 'O', 'C', 'K', '3'};

std::uint64_t fnv1a(const unsigned char* data, std::size_t n,
                    std::uint64_t h = 1469598103934665603ULL) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= data[i];
    h *= 1099511628211ULL;
  }
  return h;
}

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    for (const auto& e : v) pod(e);
  }
  void vec3s(const std::vector<Vec3>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    for (const auto& e : v) {
      pod(e.x());
      pod(e.y());
      pod(e.z());
    }
  }
  std::vector<unsigned char> bytes;
};

class Reader {
 public:
  Reader(const std::vector<unsigned char>& b, std::size_t end, std::string path)
      : bytes_(b), end_(end), path_(std::move(path)) {}
  template <class T>
  T pod() {
    if (pos_ + sizeof(T) > end_) fail("truncated");
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::size_t count(std::size_t element_size) {
    const auto n = pod<std::uint64_t>();
    if (n > (end_ - pos_) / element_size) fail("an array length is larger than the file");
    return static_cast<std::size_t>(n);
  }
  template <class T>
  std::vector<T> vec() {
    std::vector<T> v(count(sizeof(T)));
    for (auto& e : v) e = pod<T>();
    return v;
  }
  std::vector<Vec3> vec3s() {
    std::vector<Vec3> v(count(3 * sizeof(double)));
    for (auto& e : v) {
      const double x = pod<double>(), y = pod<double>(), z = pod<double>();
      e = Vec3(x, y, z);
    }
    return v;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("checkpoint '" + path_ + "' is corrupt: " + what);
  }
  bool done() const { return pos_ == end_; }

 private:
  const std::vector<unsigned char>& bytes_;
  std::size_t end_;
  std::string path_;
  std::size_t pos_ = 0;
};

void put_ledger(Writer& w, const EnergyLedger& l) {
  w.pod(l.work_gravity);
  w.pod(l.work_pair);
  w.pod(l.work_wall_contact);
  w.pod(l.work_walls_injected);
  w.pod(l.kinetic_initial);
  w.pod(l.elastic_initial);
  w.pod(l.work_body_contacts);
  w.pod(l.work_body_external);
}

EnergyLedger get_ledger(Reader& r) {
  EnergyLedger l;
  l.work_gravity = r.pod<double>();
  l.work_pair = r.pod<double>();
  l.work_wall_contact = r.pod<double>();
  l.work_walls_injected = r.pod<double>();
  l.kinetic_initial = r.pod<double>();
  l.elastic_initial = r.pod<double>();
  l.work_body_contacts = r.pod<double>();
  l.work_body_external = r.pod<double>();
  return l;
}

}  // namespace

std::uint64_t fingerprint(const std::string& text) {
  return fnv1a(reinterpret_cast<const unsigned char*>(text.data()), text.size());
}

void write_checkpoint(const std::string& path, const CheckpointState& s,
                      std::uint64_t config_fingerprint,
                      const std::vector<unsigned char>& attachment) {
  Writer w;
  for (char c : kMagic) w.pod(c);
  w.pod(config_fingerprint);
  w.pod(s.step);
  w.vec(s.id);
  w.vec3s(s.x);
  w.vec3s(s.v);
  w.vec3s(s.omega);
  w.vec3s(s.f);
  w.vec3s(s.torque);
  w.vec(s.pair_offsets);
  w.vec(s.pair_partners);
  w.vec3s(s.pair_shears);
  w.pod(s.pair_builds);
  w.vec(s.wall_offsets);
  w.vec(s.wall_indices);
  w.vec3s(s.wall_shears);
  w.vec3s(s.x_at_build);
  w.pod(s.shift_at_build);
  w.vec3s(s.f_pair);
  w.vec3s(s.t_pair);
  w.vec3s(s.f_wall);
  w.vec3s(s.t_wall);
  w.pod(s.wall_power);
  w.pod(s.pair_contacts);
  w.pod(s.wall_contacts);
  put_ledger(w, s.ledger);
  w.pod(static_cast<std::uint64_t>(s.bodies.size()));
  for (const auto& b : s.bodies) w.vec(b);
  w.vec(attachment);
  w.pod(fnv1a(w.bytes.data(), w.bytes.size()));

  check_output_path_writable(path);
  const std::string partial = partial_path_for(path);
  PartialFileGuard guard(partial);
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(w.bytes.data()),
              static_cast<std::streamsize>(w.bytes.size()));
    out.close();
    if (!out) throw RuntimeFailure("cannot write checkpoint '" + partial + "'");
  }
  commit_partial(partial, path);
  guard.release();
}

CheckpointFile read_checkpoint_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("checkpoint '" + path + "' cannot be opened");
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  if (bytes.size() < sizeof(kMagic) + 2 * sizeof(std::uint64_t) ||
      std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    throw InputError("checkpoint '" + path + "' is not a vibro checkpoint (bad header)");
  }
  const std::size_t body_end = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t stored_sum;
  std::memcpy(&stored_sum, bytes.data() + body_end, sizeof stored_sum);
  if (fnv1a(bytes.data(), body_end) != stored_sum) {
    throw InputError("checkpoint '" + path + "' is corrupt: checksum mismatch");
  }
  Reader r(bytes, body_end, path);
  for (std::size_t k = 0; k < sizeof(kMagic); ++k) r.pod<char>();
  CheckpointFile file;
  file.config_fingerprint = r.pod<std::uint64_t>();
  CheckpointState& s = file.state;
  s.step = r.pod<std::int64_t>();
  s.id = r.vec<std::int64_t>();
  s.x = r.vec3s();
  s.v = r.vec3s();
  s.omega = r.vec3s();
  s.f = r.vec3s();
  s.torque = r.vec3s();
  s.pair_offsets = r.vec<int>();
  s.pair_partners = r.vec<int>();
  s.pair_shears = r.vec3s();
  s.pair_builds = r.pod<std::int64_t>();
  s.wall_offsets = r.vec<int>();
  s.wall_indices = r.vec<int>();
  s.wall_shears = r.vec3s();
  s.x_at_build = r.vec3s();
  s.shift_at_build = r.pod<double>();
  s.f_pair = r.vec3s();
  s.t_pair = r.vec3s();
  s.f_wall = r.vec3s();
  s.t_wall = r.vec3s();
  s.wall_power = r.pod<double>();
  s.pair_contacts = r.pod<int>();
  s.wall_contacts = r.pod<int>();
  s.ledger = get_ledger(r);
  const auto nb = r.pod<std::uint64_t>();
  if (nb > 1000) r.fail("implausible body count");
  for (std::uint64_t b = 0; b < nb; ++b) s.bodies.push_back(r.vec<double>());
  file.attachment = r.vec<unsigned char>();
  if (!r.done()) r.fail("trailing bytes");
  return file;
}

CheckpointState read_checkpoint(const std::string& path, std::uint64_t expected_fingerprint) {
  CheckpointFile file = read_checkpoint_file(path);
  if (file.config_fingerprint != expected_fingerprint) {
    throw InputError("checkpoint '" + path +
                     "' was written for another configuration (its config text differs)");
  }
  return std::move(file.state);
}

}  // namespace vibro::io
