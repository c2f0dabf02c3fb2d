#include "run/run_state.hpp"

#include <cstring>
#include <type_traits>

#include "core/errors.hpp"

namespace vibro::run {

namespace {

// Bytes of the run's own state, carried in the checkpoint file's attachment.
class Bytes {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* b = reinterpret_cast<const unsigned char*>(&v);
    data.insert(data.end(), b, b + sizeof(T));
  }
  void text(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    data.insert(data.end(), s.begin(), s.end());
  }
  void doubles(const std::vector<double>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    for (double x : v) pod(x);
  }
  std::vector<unsigned char> data;
};

class BytesReader {
 public:
  BytesReader(const std::vector<unsigned char>& d, std::string path)
      : d_(d), path_(std::move(path)) {}
  template <class T>
  T pod() {
    if (pos_ + sizeof(T) > d_.size()) fail();
    T v;
    std::memcpy(&v, d_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string text() {
    const auto n = pod<std::uint64_t>();
    if (n > d_.size() - pos_) fail();
    std::string s(d_.begin() + static_cast<std::ptrdiff_t>(pos_),
                  d_.begin() + static_cast<std::ptrdiff_t>(pos_ + n));
    pos_ += n;
    return s;
  }
  std::vector<double> doubles() {
    const auto n = pod<std::uint64_t>();
    if (n > (d_.size() - pos_) / sizeof(double)) fail();
    std::vector<double> v(n);
    for (auto& x : v) x = pod<double>();
    return v;
  }
  bool done() const { return pos_ == d_.size(); }
  [[noreturn]] void fail() const {
    throw InputError("checkpoint '" + path_ + "' is corrupt: its run state is malformed");
  }

 private:
  const std::vector<unsigned char>& d_;
  std::string path_;
  std::size_t pos_ = 0;
};

}  // namespace

std::vector<unsigned char> encode_run_state(const RunState& r) {
  Bytes b;
  b.pod(kRunStateVersion);
  b.text(r.yaml_text);
  b.pod(static_cast<std::uint64_t>(r.parameters.size()));
  for (const auto& [k, v] : r.parameters) {
    b.text(k);
    b.text(v);
  }
  b.pod(static_cast<std::int64_t>(r.threads));
  b.pod(r.checkpoint_every);
  b.pod(r.spool_length);
  b.pod(r.spool_hash);
  b.pod(r.max_ledger_residual);
  b.pod(static_cast<std::uint64_t>(r.averages.size()));
  for (const auto& a : r.averages) b.doubles(a);
  b.text(r.git_describe);
  b.pod(static_cast<std::uint64_t>(r.inputs.size()));
  for (const auto& d : r.inputs) {
    b.text(d.attribute);
    b.text(d.path);
    b.text(d.sha256);
  }
  b.pod(r.lid_force_sum_n);
  b.pod(r.lid_force_samples);
  b.doubles(r.interval_sums);
  b.pod(r.interval_steps);
  return std::move(b.data);
}

RunState decode_run_state(const std::vector<unsigned char>& data, const std::string& path) {
  BytesReader b(data, path);
  const auto version = b.pod<std::uint32_t>();
  if (version < kOldestRunStateVersion || version > kRunStateVersion) {
    // Version 1 (before the inputs' digests) and anything newer than this build.
    const std::string expected =
        kOldestRunStateVersion == kRunStateVersion
            ? std::to_string(kRunStateVersion)
            : std::to_string(kOldestRunStateVersion) + " to " + std::to_string(kRunStateVersion);
    throw InputError("checkpoint '" + path + "' holds a run state of version " +
                     std::to_string(version) + ", expected " + expected +
                     " (written by another vibro, or corrupt): start afresh without --resume");
  }
  RunState r;
  r.yaml_text = b.text();
  const auto n = b.pod<std::uint64_t>();
  if (n > 100000) b.fail();
  for (std::uint64_t k = 0; k < n; ++k) {
    std::string key = b.text();
    r.parameters[key] = b.text();
  }
  r.threads = static_cast<int>(b.pod<std::int64_t>());
  r.checkpoint_every = b.pod<std::int64_t>();
  r.spool_length = b.pod<std::uint64_t>();
  r.spool_hash = b.pod<std::uint64_t>();
  r.max_ledger_residual = b.pod<double>();
  const auto m = b.pod<std::uint64_t>();
  if (m > 64) b.fail();
  for (std::uint64_t k = 0; k < m; ++k) r.averages.push_back(b.doubles());
  r.git_describe = b.text();
  const auto inputs = b.pod<std::uint64_t>();
  if (inputs > 16) b.fail();
  for (std::uint64_t k = 0; k < inputs; ++k) {
    InputDigest d;
    d.attribute = b.text();
    d.path = b.text();
    d.sha256 = b.text();
    r.inputs.push_back(std::move(d));
  }
  // Every version read (kOldestRunStateVersion on) has the lid's load and the interval's sums.
  r.lid_force_sum_n = b.pod<double>();
  r.lid_force_samples = b.pod<std::uint64_t>();
  r.interval_sums = b.doubles();
  r.interval_steps = b.pod<std::int64_t>();
  if (!b.done()) b.fail();
  return r;
}

}  // namespace vibro::run
