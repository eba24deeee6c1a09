#include "exo/common/asset_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace exo {

std::string userDataDir() {
  if (const char* env = std::getenv("EXOSTUDIO_USER_DATA"); env && *env) return env;
  std::string base;
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && xdg[0] == '/') {
    base = xdg;
  } else if (const char* home = std::getenv("HOME"); home && *home) {
    base = std::string(home) + "/.local/share";
  } else {
    return {};
  }
  return base + "/ExoStudio/Exo Studio";
}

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
  add(userDataDir());
  return dirs;
}

}  // namespace exo
