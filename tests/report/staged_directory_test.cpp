// Tests of report/staged_directory.hpp and report/file_output.hpp: DIR replaced in one step,
// leftovers of killed runs removed, live runs left alone, errors naming the file and errno.
// Oracle: the directory listings and file contents on disk.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "report/file_output.hpp"
#include "report/staged_directory.hpp"
#include "tests/cli/cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using pmloci::cli::test::read_text;
using pmloci::cli::test::TempDir;
using pmloci::cli::test::write_text;
namespace rp = pmloci::report;

std::set<std::string> names(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

TEST(StagedDirectory, CommitCreatesAMissingDirectory) {
  TempDir tmp;
  const fs::path dir = tmp / "out";
  {
    rp::StagedDirectory stage(dir.string());
    EXPECT_EQ(fs::path(stage.path()).parent_path(), tmp.path());
    EXPECT_EQ(fs::path(stage.path()).filename().string().rfind(".out.pmloci-", 0), 0u);
    write_text(fs::path(stage.path()) / "a.txt", "new");
    EXPECT_FALSE(fs::exists(dir));  // nothing visible before the commit
    stage.commit();
  }
  EXPECT_EQ(read_text(dir / "a.txt"), "new");
  EXPECT_EQ(names(tmp.path()), (std::set<std::string>{"out"}));
}

TEST(StagedDirectory, CommitReplacesThePreviousContentAsAWhole) {
  TempDir tmp;
  const fs::path dir = tmp / "out";
  fs::create_directory(dir);
  write_text(dir / "a.txt", "old");
  write_text(dir / "only_old.txt", "old");
  {
    rp::StagedDirectory stage(dir.string());
    write_text(fs::path(stage.path()) / "a.txt", "new");
    EXPECT_EQ(read_text(dir / "a.txt"), "old");
    stage.commit();
  }
  EXPECT_EQ(names(dir), (std::set<std::string>{"a.txt"}));
  EXPECT_EQ(read_text(dir / "a.txt"), "new");
  EXPECT_EQ(names(tmp.path()), (std::set<std::string>{"out"}));
}

TEST(StagedDirectory, WithoutCommitDirIsUntouchedAndNothingIsLeft) {
  TempDir tmp;
  const fs::path dir = tmp / "out";
  fs::create_directory(dir);
  write_text(dir / "a.txt", "old");
  {
    rp::StagedDirectory stage(dir.string());
    write_text(fs::path(stage.path()) / "a.txt", "new");
  }
  EXPECT_EQ(read_text(dir / "a.txt"), "old");
  EXPECT_EQ(names(tmp.path()), (std::set<std::string>{"out"}));
  // The missing ancestors it created go too: no empty directory is left behind.
  { rp::StagedDirectory stage((tmp / "a" / "b" / "out").string()); }
  EXPECT_EQ(names(tmp.path()), (std::set<std::string>{"out"}));
}

// A killed run's staging directory is not locked: the next run removes it. A live run's is
// locked: it stays. Names that only look alike stay too.
TEST(StagedDirectory, RemovesLeftoversOfKilledRunsOnly) {
  TempDir tmp;
  const fs::path dir = tmp / "out";
  fs::create_directories(tmp / ".out.pmloci-dead01" / "sub");
  write_text(tmp / ".out.pmloci-dead01" / "sub" / "f", "x");
  fs::create_directory(tmp / ".out.pmloci-live01");
  fs::create_directory(tmp / ".out.pmloci-toolong");
  fs::create_directory(tmp / ".other.pmloci-dead02");
  const int fd = ::open((tmp / ".out.pmloci-live01").c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  EXPECT_EQ(rp::remove_stale_staging(dir.string()), 1);
  EXPECT_EQ(names(tmp.path()), (std::set<std::string>{".out.pmloci-live01", ".out.pmloci-toolong",
                                                      ".other.pmloci-dead02"}));
  ::close(fd);
  // Construction cleans up as well.
  { rp::StagedDirectory stage(dir.string()); }
  EXPECT_EQ(names(tmp.path()),
            (std::set<std::string>{".out.pmloci-toolong", ".other.pmloci-dead02"}));
}

// A backup left between the two renames of the fallback commit is the previous content: with DIR
// missing it is put back, not removed.
TEST(StagedDirectory, RestoresABackupWhenDirIsMissing) {
  TempDir tmp;
  const fs::path dir = tmp / "out";
  fs::create_directory(tmp / ".out.pmloci-old-abc123");
  write_text(tmp / ".out.pmloci-old-abc123" / "analysis.json", "previous");
  rp::remove_stale_staging(dir.string());
  EXPECT_EQ(read_text(dir / "analysis.json"), "previous");
  EXPECT_EQ(names(tmp.path()), (std::set<std::string>{"out"}));
}

TEST(StagedDirectory, ReplacesOnlyWhatAnalyzeWrote) {
  TempDir tmp;
  EXPECT_TRUE(rp::replaceable_output((tmp / "missing").string()));
  fs::create_directory(tmp / "empty");
  EXPECT_TRUE(rp::replaceable_output((tmp / "empty").string()));
  fs::create_directory(tmp / "foreign");
  write_text(tmp / "foreign" / "thesis.tex", "x");
  EXPECT_FALSE(rp::replaceable_output((tmp / "foreign").string()));
  write_text(tmp / "foreign" / "analysis.json", "{\"command\": \"sweep\"}");
  EXPECT_FALSE(rp::replaceable_output((tmp / "foreign").string()));
  fs::create_directory(tmp / "previous");
  write_text(tmp / "previous" / "analysis.json", "{\"command\": \"analyze\"}");
  EXPECT_TRUE(rp::replaceable_output((tmp / "previous").string()));
  write_text(tmp / "file", "x");
  EXPECT_FALSE(rp::replaceable_output((tmp / "file").string()));
}

// Oracle: the system's reason for a write into a full file system (a 4 KiB tmpfs) is ENOSPC,
// named with the destination; nothing is left behind.
TEST(FileOutput, FullFileSystemNamesTheDestinationAndEnospc) {
  TempDir tmp;
  const fs::path mnt = tmp / "mnt";
  fs::create_directory(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=4k") != 0) {
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root / CAP_SYS_ADMIN)";
  }
  const std::string big(64 * 1024, 'x');
  const std::string target = (mnt / "big.txt").string();
  try {
    rp::write_file_atomically(target, big);
    ADD_FAILURE() << "no error on a full file system";
  } catch (const rp::OutputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(target + ":", 0), 0u) << message;
    EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
  }
  EXPECT_TRUE(fs::is_empty(mnt));
  // A copy names its destination too.
  write_text(tmp / "source.txt", big);
  try {
    rp::copy_file((tmp / "source.txt").string(), target);
    ADD_FAILURE() << "no error on a full file system";
  } catch (const rp::OutputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(target + ":", 0), 0u) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(mnt));
  ::umount(mnt.c_str());
}

TEST(FileOutput, CopyOfAMissingSourceNamesTheSource) {
  TempDir tmp;
  try {
    rp::copy_file((tmp / "missing").string(), (tmp / "copy").string());
    ADD_FAILURE() << "no error";
  } catch (const rp::OutputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((tmp / "missing").string(), 0), 0u) << e.what();
  }
  EXPECT_FALSE(fs::exists(tmp / "copy"));
}

}  // namespace
