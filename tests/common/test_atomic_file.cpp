#include <gtest/gtest.h>

#include <filesystem>

#include "exo/common/atomic_file.hpp"
#include "exo/testing/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {
fs::path freshDir(const std::string& name) {
  return exo::testing::scratchDir(name);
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

TEST(AtomicFile, ReadingADirectorySaysItIsOne) {  // #9: an ifstream opens it and reads ""
  const fs::path d = freshDir("atomic_dir");
  try {
    (void)exo::readFile(d.string());
    FAIL() << "read a directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'" + d.string() + "': Is a directory"), std::string::npos)
        << e.what();
  }
  fs::remove_all(d);
}
