#include "io/sha256.hpp"

#include <openssl/evp.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

namespace vibro::io {

namespace {

// One EVP digest context, freed on every path out.
class Sha256 {
 public:
  Sha256() : ctx_(EVP_MD_CTX_new(), &EVP_MD_CTX_free) {
    if (!ctx_ || EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr) != 1) {
      throw RuntimeFailure("sha256: OpenSSL could not start a SHA-256 digest");
    }
  }
  void update(const char* data, std::size_t n) {
    if (n > 0 && EVP_DigestUpdate(ctx_.get(), data, n) != 1) {
      throw RuntimeFailure("sha256: OpenSSL could not update a SHA-256 digest");
    }
  }
  std::string hex() {
    std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
    unsigned int len = 0;
    if (EVP_DigestFinal_ex(ctx_.get(), md.data(), &len) != 1) {
      throw RuntimeFailure("sha256: OpenSSL could not finish a SHA-256 digest");
    }
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    for (unsigned int i = 0; i < len; ++i) {
      out += kHex[md[i] >> 4];
      out += kHex[md[i] & 15];
    }
    return out;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx_;
};

}  // namespace

std::string sha256_hex(const std::string& bytes) {
  Sha256 d;
  d.update(bytes.data(), bytes.size());
  return d.hex();
}

std::string sha256_hex_of_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path + "' to take its sha256 digest");
  Sha256 d;
  std::array<char, 1 << 16> buf{};
  while (in) {
    in.read(buf.data(), buf.size());
    d.update(buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError("cannot read '" + path + "' to take its sha256 digest");
  return d.hex();
}

std::string digest_path_for(const std::string& run_path) { return run_path + ".sha256"; }

void write_digest_file(const std::string& run_path) {
  const std::string line = sha256_hex_of_file(run_path) + "  " +
                           std::filesystem::path(run_path).filename().string() + "\n";
  AtomicOutputFile out(digest_path_for(run_path));
  out.stream() << line;
  out.commit();
}

}  // namespace vibro::io
