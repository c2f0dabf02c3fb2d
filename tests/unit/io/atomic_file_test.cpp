// AtomicOutputFile and check_output_path_writable: an output appears whole or not at all, and a
// path that cannot be written is refused as bad input before anything is created.
#include "io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/errors.hpp"
#include "unit/scratch_dir_fixture.hpp"

namespace vibro::io {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public testing::ScratchDirTest {
 protected:
  AtomicFileTest() : ScratchDirTest("vibro_atomic_") {}
};

std::string contents(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The InputError message of check_output_path_writable(file), or "" if it did not throw.
std::string refusal(const std::string& file) {
  try {
    check_output_path_writable(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(AtomicFileTest, CommitRenamesPartialOntoPath) {
  const std::string file = path("table.csv");
  AtomicOutputFile out(file);
  EXPECT_EQ(out.partial_path(), file + ".partial");
  out.stream() << "a,b\n1,2\n";
  EXPECT_TRUE(fs::exists(file + ".partial"));
  EXPECT_FALSE(fs::exists(file));
  out.commit();
  EXPECT_EQ(contents(file), "a,b\n1,2\n");
  EXPECT_FALSE(fs::exists(file + ".partial"));
  EXPECT_THROW(out.commit(), RuntimeFailure);
}

TEST_F(AtomicFileTest, WithoutCommitNothingIsLeftAndOldFileSurvives) {
  const std::string file = path("table.csv");
  { std::ofstream(file) << "old"; }
  {
    AtomicOutputFile out(file);
    out.stream() << "half a table";
  }
  EXPECT_FALSE(fs::exists(file + ".partial"));
  EXPECT_EQ(contents(file), "old");
}

TEST_F(AtomicFileTest, CommitReplacesOldFile) {
  const std::string file = path("table.csv");
  { std::ofstream(file) << "old"; }
  AtomicOutputFile out(file);
  out.stream() << "new";
  out.commit();
  EXPECT_EQ(contents(file), "new");
}

TEST_F(AtomicFileTest, MovedFileCommitsOnce) {
  const std::string file = path("table.csv");
  AtomicOutputFile first(file);
  first.stream() << "x";
  AtomicOutputFile second(std::move(first));
  second.commit();
  EXPECT_EQ(contents(file), "x");
}

TEST_F(AtomicFileTest, MissingDirectoryIsInputError) {
  const std::string file = path("no_such_dir/table.csv");
  const std::string message = refusal(file);
  EXPECT_NE(message.find("output path '" + file + "'"), std::string::npos) << message;
  EXPECT_NE(message.find("directory '" + path("no_such_dir") + "' does not exist"),
            std::string::npos)
      << message;
  EXPECT_THROW(AtomicOutputFile{file}, InputError);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(AtomicFileTest, ParentThatIsAFileOrPathThatIsADirectoryIsInputError) {
  { std::ofstream(path("plain")) << ""; }
  EXPECT_NE(refusal(path("plain/table.csv")).find("is not a directory"), std::string::npos);
  EXPECT_NE(refusal(dir_.string()).find("is a directory"), std::string::npos);
  EXPECT_NE(refusal(dir_.string() + "/").find("is a directory"), std::string::npos);
  EXPECT_FALSE(refusal("").empty());
}

TEST_F(AtomicFileTest, WritableDirectoryAndBareFileNameAreAccepted) {
  EXPECT_EQ(refusal(path("table.csv")), "");
  EXPECT_EQ(refusal("bare_name_in_working_dir.csv"), "");  // checks "." without creating
  EXPECT_FALSE(fs::exists("bare_name_in_working_dir.csv"));
}

// Root may write anywhere, so as root the check runs in a child that drops to user nobody.
TEST_F(AtomicFileTest, UnwritableDirectoryIsInputError) {
  const fs::path locked = dir_ / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read |
                              fs::perms::others_exec);
  const std::string file = (locked / "table.csv").string();
  const auto refused = [&]() {
    const std::string message = refusal(file);
    return message.find("directory '" + locked.string() + "' is not writable") != std::string::npos;
  };
  if (::geteuid() != 0) {
    EXPECT_TRUE(refused()) << refusal(file);
  } else {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const bool dropped = ::setgid(65534) == 0 && ::setuid(65534) == 0;
      ::_exit(dropped && refused() ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_TRUE(fs::is_empty(locked));
}

// procfs refuses to create files for every user, root included, although access(2) grants root
// write permission: the check must try the creation (it was exit 1 after the work, issue 12).
TEST_F(AtomicFileTest, DirectoryRefusingCreationIsInputErrorEvenForRoot) {
  const std::string message = refusal("/proc/vibro_table.csv");
  EXPECT_NE(message.find("directory '/proc' is not writable"), std::string::npos) << message;
}

TEST_F(AtomicFileTest, WritabilityProbeLeavesNothingBehind) {
  EXPECT_EQ(refusal(path("table.csv")), "");
  EXPECT_TRUE(fs::is_empty(dir_));
}

// The test hook inject_rename_failure_for(NAME) (--test-fail-rename NAME) fails the final rename of
// outputs named NAME, and only those: a RuntimeFailure, and neither the file nor its partial stays.
TEST_F(AtomicFileTest, InjectedRenameFailureLeavesNoFile) {
  const std::string file = path("table.csv");
  inject_rename_failure_for("table.csv");
  {
    AtomicOutputFile out(file);
    out.stream() << "a,b\n";
    EXPECT_THROW(out.commit(), RuntimeFailure);
  }
  {
    AtomicOutputFile other(path("other.csv"));
    other.stream() << "a,b\n";
    other.commit();
  }
  inject_rename_failure_for("");
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file + ".partial"));
  EXPECT_EQ(contents(path("other.csv")), "a,b\n");
}

TEST_F(AtomicFileTest, GuardRemovesUnlessReleased) {
  const std::string file = path("scratch");
  {
    std::ofstream(file) << "x";
    PartialFileGuard guard(file);
  }
  EXPECT_FALSE(fs::exists(file));
  {
    std::ofstream(file) << "x";
    PartialFileGuard guard(file);
    guard.release();
  }
  EXPECT_TRUE(fs::exists(file));
}

}  // namespace
}  // namespace vibro::io
