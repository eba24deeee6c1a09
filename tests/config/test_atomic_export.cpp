// A kill during export never leaves a half file (SPEC 7; exo::writeFileAtomic). A child process
// exports two different configurations alternately to the same path as fast as it can; the
// parent SIGKILLs it at pseudo-random moments (fixed seed) and checks that the target is then
// exactly one of the two complete files and verifies.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include "exo/common/atomic_file.hpp"
#include "exo/config/config_file.hpp"
#include "exo/config/validate.hpp"
#include "fixtures.hpp"

using namespace exo::config;
using namespace exo::project;

TEST(AtomicExport, KillingTheWriterLeavesTheOldOrTheNewFileNeverAHalfOne) {
  const std::string dir = fixture::freshDir("atomic");
  const std::string path = dir + "/device.json";
  const auto& key = fixture::testKeys();
  const DeviceConfig a = fixture::sampleSemiActive(120.0);
  const DeviceConfig b = fixture::sampleSemiActive(100.0);
  const std::string text_a = encodeConfigFile(a, &key.secret_key);
  const std::string text_b = encodeConfigFile(b, &key.secret_key);
  ASSERT_NE(text_a, text_b);
  exportConfigFile(path, a, key.secret_key);

  std::mt19937 rng(20261212);
  std::uniform_int_distribution<int> delay_us(200, 20000);
  int saw_a = 0, saw_b = 0;
  for (int round = 0; round < 25; ++round) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      try {
        for (int i = 0;; ++i) exportConfigFile(path, i % 2 == 0 ? b : a, key.secret_key);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "child: %s\n", e.what());
        ::_exit(3);  // the parent then sees an exit, not the kill, and fails
      }
    }
    ::usleep(static_cast<useconds_t>(delay_us(rng)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
    const std::string now = exo::readFile(path);
    ASSERT_TRUE(now == text_a || now == text_b)
        << "round " << round << ": a file of " << now.size() << " bytes";
    (now == text_a ? saw_a : saw_b)++;
    ReadOptions o;
    o.public_key = &key.public_key;
    EXPECT_TRUE(readConfigText(now, o).ok());
  }
  EXPECT_EQ(saw_a + saw_b, 25);
  std::filesystem::remove_all(dir);
}

TEST(AtomicExport, AnUnsafeExportWritesNothingAndKeepsTheOldFile) {
  const std::string dir = fixture::freshDir("unsafe");
  const std::string path = dir + "/device.json";
  const auto& key = fixture::testKeys();
  exportConfigFile(path, fixture::sampleSemiActive(), key.secret_key);
  const std::string before = exo::readFile(path);
  DeviceConfig bad = fixture::sampleSemiActive(100.0);
  bad.limits.max_assist_torque_Nm = 1.0;
  EXPECT_THROW(exportConfigFile(path, bad, key.secret_key), UnsafeConfigError);
  EXPECT_EQ(exo::readFile(path), before);
  std::filesystem::remove_all(dir);
}
