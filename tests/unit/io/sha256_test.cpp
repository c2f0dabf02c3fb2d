// SHA-256 of texts and files (OpenSSL): the FIPS 180-2 test vectors, and the digest file beside a
// run file in the format of sha256sum.
#include "io/sha256.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"

namespace vibro::io {

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, DigestFileBesideTheRunFile) {
  const auto dir = std::filesystem::temp_directory_path() / "vibro_sha256_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string run = (dir / "run.h5").string();
  std::ofstream(run) << "abc";
  EXPECT_EQ(sha256_hex_of_file(run), sha256_hex("abc"));
  write_digest_file(run);
  std::ifstream in(digest_path_for(run));
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), sha256_hex("abc") + "  run.h5\n");
  EXPECT_FALSE(std::filesystem::exists(digest_path_for(run) + ".partial"));
  EXPECT_THROW(sha256_hex_of_file((dir / "missing").string()), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace vibro::io
