// OutputLock: one writer per output. A second lock on the same output (another process, or the
// same one) is refused at once naming the output; the lock file goes with its holder, and a lock
// file left by a killed process does not block.
#include "io/output_lock.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "unit/scratch_dir_fixture.hpp"

namespace vibro::io {
namespace {

namespace fs = std::filesystem;

class OutputLockTest : public testing::ScratchDirTest {
 protected:
  OutputLockTest() : ScratchDirTest("vibro_lock_") {}
};

// The InputError message of taking the lock of `output`, or "" if it was taken.
std::string refusal(const std::string& output) {
  try {
    OutputLock lock(output, "--out");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(OutputLockTest, SecondWriterIsRefusedNamingTheOutput) {
  const std::string out = path("run.h5");
  {
    OutputLock first(out, "--out");
    EXPECT_TRUE(fs::exists(lock_path_for(out)));
    EXPECT_NE(refusal(out).find("another vibro is writing " + out), std::string::npos);
    // Another process is refused too (flock locks are per open file, not per process).
    const pid_t child = ::fork();
    if (child == 0)
      ::_exit(refusal(out).find("another vibro is writing") != std::string::npos ? 0 : 1);
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_FALSE(fs::exists(lock_path_for(out)));  // removed by its holder
  EXPECT_EQ(refusal(out), "");                   // and free again
}

TEST_F(OutputLockTest, StaleLockFileDoesNotBlock) {
  const std::string out = path("run.h5");
  std::ofstream(lock_path_for(out)) << "left by a killed run";
  EXPECT_EQ(refusal(out), "");
}

TEST_F(OutputLockTest, LinkAtTheLockNameIsRefusedNotFollowed) {
  const std::string out = path("run.h5");
  std::ofstream(path("victim")) << "precious";
  fs::create_symlink(path("victim"), lock_path_for(out));
  EXPECT_NE(refusal(out).find("cannot create its lock file"), std::string::npos);
  std::ifstream in(path("victim"));
  std::string text;
  in >> text;
  EXPECT_EQ(text, "precious");
}

}  // namespace
}  // namespace vibro::io
