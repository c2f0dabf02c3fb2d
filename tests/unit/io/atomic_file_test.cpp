// AtomicOutputFile and check_output_path_writable: an output appears whole or not at all, and a
// path that cannot be written is refused as bad input before anything is created.
#include "io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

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

// Issue 24.2: a symlink planted at the temporary name is replaced, never written through.
TEST_F(AtomicFileTest, PlantedLinkAtPartialNameIsNotFollowed) {
  const std::string file = path("out.csv");
  std::ofstream(path("victim")) << "precious";
  fs::create_symlink(path("victim"), file + ".partial");
  AtomicOutputFile out(file);
  out.stream() << "a,b\n";
  out.commit();
  EXPECT_EQ(contents(path("victim")), "precious");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(file)));
  EXPECT_EQ(contents(file), "a,b\n");
}

TEST_F(AtomicFileTest, OutputThatIsNotARegularFileIsRefused) {
  auto refusal_of = [](const std::string& file) {
    try {
      check_output_is_regular_file(file, "--out");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal_of("/dev/null").find("--out '/dev/null' exists and is a character device"),
            std::string::npos);
  fs::create_symlink("/dev/null", path("link"));
  EXPECT_NE(refusal_of(path("link")).find("a link to a character device"), std::string::npos);
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
  EXPECT_NE(refusal_of(path("fifo")).find("is a FIFO"), std::string::npos);
  EXPECT_NE(refusal_of(dir_.string()).find("is a directory"), std::string::npos);
  EXPECT_NE(refusal(path("fifo")).find("is a FIFO"), std::string::npos);  // the writers' check
  std::ofstream(path("old.csv")) << "x";
  fs::create_symlink(path("old.csv"), path("link_to_file"));
  EXPECT_EQ(refusal_of(path("old.csv")), "");
  EXPECT_EQ(refusal_of(path("link_to_file")), "");
  EXPECT_EQ(refusal_of(path("new.csv")), "");
}

// Issue 24: what --resume reads back is only ever a regular file; nothing else is opened.
TEST_F(AtomicFileTest, OwnFileThatIsNotARegularFileIsRefused) {
  auto refusal_of = [](const std::string& file) {
    try {
      check_own_file_if_present(file, "checkpoint");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_FALSE(check_own_file_if_present(path("absent"), "checkpoint"));
  std::ofstream(path("ckpt")) << "x";
  EXPECT_TRUE(check_own_file_if_present(path("ckpt"), "checkpoint"));
  const std::string expected = ", expected a regular file written by vibro";
  // A FIFO without a writer: an open would block, so a return at all shows none was made.
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
  EXPECT_NE(refusal_of(path("fifo")).find("checkpoint '" + path("fifo") + "' is a FIFO" + expected),
            std::string::npos);
  EXPECT_NE(refusal_of(dir_.string()).find("is a directory" + expected), std::string::npos);
  fs::create_symlink("ckpt", path("link"));
  EXPECT_NE(refusal_of(path("link")).find("is a symbolic link (to 'ckpt')" + expected),
            std::string::npos);
  fs::create_symlink("nothing", path("dangling"));
  EXPECT_NE(refusal_of(path("dangling")).find("is a symbolic link (to 'nothing')" + expected),
            std::string::npos);
  fs::create_symlink("fifo", path("link_to_fifo"));
  EXPECT_NE(refusal_of(path("link_to_fifo")).find("is a symbolic link"), std::string::npos);
}

TEST_F(AtomicFileTest, NamesApartFromInputsAndEachOthersTemporaries) {
  auto refusal_of = [](const std::vector<NamedFile>& outputs, const std::vector<NamedFile>& in) {
    try {
      check_names_apart(outputs, in);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const NamedFile out{path("run.h5"), "--out", {path("run.h5.ckpt"), path("run.h5.spool")}};
  const NamedFile config{path("c.yaml"), "config file"};
  EXPECT_EQ(refusal_of({out, {path("fs.csv"), "--final-state"}}, {config}), "");
  EXPECT_NE(refusal_of({out, {path("run.h5.ckpt"), "--final-state"}}, {config})
                .find("--final-state '" + path("run.h5.ckpt") + "' is the temporary name '" +
                      path("run.h5.ckpt") + "' of --out '" + path("run.h5") + "'"),
            std::string::npos);
  EXPECT_NE(refusal_of({{path("c.yaml"), "scene.save_packing"}}, {config})
                .find("scene.save_packing '" + path("c.yaml") + "' is the config file"),
            std::string::npos);
  EXPECT_NE(refusal_of({out}, {{path("run.h5.spool"), "packing"}})
                .find("packing '" + path("run.h5.spool") + "' is the temporary name"),
            std::string::npos);
}

// A working directory deeper than PATH_MAX: getcwd fails, and two different relative names used
// to normalise to the same empty path ("output is the config file").
TEST_F(AtomicFileTest, DeepWorkingDirectoryKeepsNamesApart) {
  const fs::path here = fs::current_path();
  const int pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir_.c_str()) != 0) ::_exit(3);
    const std::string name(200, 'd');
    for (int i = 0; i < 25; ++i) {
      if (::mkdir(name.c_str(), 0700) != 0 || ::chdir(name.c_str()) != 0) ::_exit(3);
    }
    std::ofstream("c.yaml") << "x";
    try {
      check_output_is_not_input("run.h5", "--out", "c.yaml", "config file");
    } catch (const InputError&) {
      ::_exit(1);
    }
    try {
      check_output_is_not_input("c.yaml", "--out", "./c.yaml", "config file");
    } catch (const InputError&) {
      ::_exit(0);
    }
    ::_exit(2);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  fs::current_path(here);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: different names refused, 2: the same one accepted";
}

}  // namespace
}  // namespace vibro::io
