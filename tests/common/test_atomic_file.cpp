#include <gtest/gtest.h>

#include <filesystem>

#include "exo/common/atomic_file.hpp"

namespace fs = std::filesystem;

namespace {
fs::path freshDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("exo_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(AtomicFile, WritesAndReplacesLeavingNoTemporaryFiles) {
  const fs::path d = freshDir("atomic");
  const std::string path = (d / "a.json").string();
  exo::writeFileAtomic(path, "first");
  exo::writeFileAtomic(path, "second version");
  EXPECT_EQ(exo::readFile(path), "second version");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++entries;
  EXPECT_EQ(entries, 1);
  fs::remove_all(d);
}

TEST(AtomicFile, FailureNamesThePathAndKeepsNothing) {
  const std::string path = "/nonexistent-dir-exo/x.json";
  try {
    exo::writeFileAtomic(path, "x");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  EXPECT_THROW(exo::readFile(path), std::runtime_error);
}
