#include "exo/common/asset_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace exo {

std::vector<std::string> assetSearchPath(const std::string& compiled_dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> dirs;
  auto add = [&](const fs::path& p) {
    std::error_code ec;
    if (!p.empty() && fs::is_directory(p, ec)) {
      const std::string s = fs::weakly_canonical(p, ec).string();
      for (const auto& d : dirs)
        if (d == s) return;
      dirs.push_back(s);
    }
  };
  if (const char* env = std::getenv("EXOSTUDIO_ASSETS"); env && *env) add(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) add(exe.parent_path() / ".." / "share" / "exostudio");
  add(compiled_dir);
  return dirs;
}

}  // namespace exo
