// Outputs never replace the wrong thing: device nodes, FIFOs and dangling links are refused,
// links to files are written through, and a killed writer's temporaries are cleaned up.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/common/file_target.hpp"
#include "exo/testing/scratch_dir.hpp"

namespace fs = std::filesystem;
using exo::InputError;

namespace {
int countTemporaries(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) ++n;
  return n;
}
}  // namespace

TEST(FileTarget, ADeviceNodeIsRefusedAndLeftAsItIs) {
  // As root, --csv /dev/null replaced /dev/null with a regular file.
  EXPECT_THROW(exo::writeFileAtomic("/dev/null", "x"), InputError);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  try {
    exo::resolveWriteTarget("/dev/null", "csv");
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "csv");
    EXPECT_NE(std::string(e.what()).find("'/dev/null' is a character device"), std::string::npos);
  }
}

TEST(FileTarget, AFifoADirectoryAndADanglingLinkAreRefused) {
  const fs::path d = exo::testing::scratchDir("target-kinds");
  ASSERT_EQ(::mkfifo((d / "pipe").c_str(), 0644), 0);
  EXPECT_THROW(exo::writeFileAtomic((d / "pipe").string(), "x"), InputError);
  EXPECT_TRUE(fs::is_fifo(d / "pipe"));
  EXPECT_THROW(exo::writeFileAtomic(d.string(), "x"), InputError);
  fs::create_symlink(d / "missing", d / "dangling");
  EXPECT_THROW(exo::writeFileAtomic((d / "dangling").string(), "x"), InputError);
  fs::create_symlink("/dev/null", d / "to-null");
  EXPECT_THROW(exo::writeFileAtomic((d / "to-null").string(), "x"), InputError);
  EXPECT_TRUE(fs::is_symlink(d / "to-null"));
  fs::remove_all(d);
}

TEST(FileTarget, ALinkToAFileIsWrittenThroughAndKept) {
  const fs::path d = exo::testing::scratchDir("target-link");
  exo::writeFileAtomic((d / "real.csv").string(), "old");
  fs::create_symlink("real.csv", d / "link.csv");
  exo::writeFileAtomic((d / "link.csv").string(), "new");
  EXPECT_TRUE(fs::is_symlink(d / "link.csv"));
  EXPECT_EQ(exo::readFile((d / "real.csv").string()), "new");
  fs::remove_all(d);
}

TEST(FileTarget, SameFileFollowsLinksAndRelativePaths) {
  const fs::path d = exo::testing::scratchDir("target-same");
  exo::writeFileAtomic((d / "a").string(), "a");
  fs::create_symlink(d / "a", d / "l");
  fs::create_hard_link(d / "a", d / "h");
  EXPECT_TRUE(exo::isSameFile((d / "a").string(), (d / "l").string()));
  EXPECT_TRUE(exo::isSameFile((d / "a").string(), (d / "h").string()));
  EXPECT_TRUE(exo::isSameFile((d / "x").string(), (d / "." / "x").string()));  // neither exists
  EXPECT_FALSE(exo::isSameFile((d / "a").string(), (d / "x").string()));
  fs::remove_all(d);
}

TEST(FileTarget, AKilledWritersTemporaryIsRemovedByTheNextWriteALiveOnesIsNot) {
  // kill -9 mid-write left .NAME.tmp-XXXXXX files beside the target (3 of 266 kills).
  const fs::path d = exo::testing::scratchDir("target-stale");
  const std::string target = (d / "out.csv").string();
  const std::string stale = (d / ".out.csv.tmp-ABC123").string();
  std::ofstream(stale) << "half";
  // A writer that holds its temporary's lock, as writeFileAtomic does, until it is killed.
  const std::string live = (d / ".out.csv.tmp-LIVE00").string();
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    const int fd = ::open(live.c_str(), O_CREAT | O_WRONLY, 0600);
    ::flock(fd, LOCK_EX);
    (void)!::write(ready[1], "r", 1);
    ::pause();
    ::_exit(0);
  }
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  exo::writeFileAtomic(target, "one");
  EXPECT_FALSE(fs::exists(stale));  // nobody holds it: removed
  EXPECT_TRUE(fs::exists(live));    // its writer is alive: kept
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  exo::writeFileAtomic(target, "two");
  EXPECT_EQ(countTemporaries(d), 0);
  EXPECT_EQ(exo::readFile(target), "two");
  // Other files that only look similar are not touched.
  std::ofstream(d / ".other.csv.tmp-ABC123") << "x";
  std::ofstream(d / ".out.csv.tmp-TOOLONG1") << "x";
  exo::writeFileAtomic(target, "three");
  EXPECT_EQ(countTemporaries(d), 2);
  ::close(ready[0]);
  ::close(ready[1]);
  fs::remove_all(d);
}
