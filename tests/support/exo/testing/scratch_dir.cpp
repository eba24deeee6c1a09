#include "exo/testing/scratch_dir.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace exo::testing {
namespace {

namespace fs = std::filesystem;

// Created on first use; removed by the static destructor at normal exit. Forked children leave
// through _exit or exec, so they never remove their parent's directory.
class ScratchRoot {
 public:
  ScratchRoot() {
    std::string pattern = (fs::temp_directory_path() / "exo_tests_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
    owner_ = ::getpid();
  }
  ~ScratchRoot() {
    if (::getpid() != owner_) return;
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchRoot(const ScratchRoot&) = delete;
  ScratchRoot& operator=(const ScratchRoot&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  pid_t owner_ = 0;
};

}  // namespace

std::string scratchDir(const std::string& name) {
  static const ScratchRoot root;
  const fs::path d = root.path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

}  // namespace exo::testing
