#pragma once
// Where the studio's assets (presets, schema) are found, in this order:
//   1. the directory in the environment variable EXOSTUDIO_ASSETS,
//   2. <directory of the running executable>/../share/exostudio (the installed .deb layout),
//   3. the compile-time source-tree directory (EXOSTUDIO_ASSET_DIR, for the build tree).
// Only existing directories are returned (docs/decisions.md D-TORQUE-8).

#include <string>
#include <vector>

namespace exo {

/// The search path above; `compiled_dir` is item 3 (pass EXOSTUDIO_ASSET_DIR; may be empty).
std::vector<std::string> assetSearchPath(const std::string& compiled_dir);

#ifdef EXOSTUDIO_ASSET_DIR
/// The search path with this program's compile-time asset directory.
inline std::vector<std::string> defaultAssetSearchPath() {
  return assetSearchPath(EXOSTUDIO_ASSET_DIR);
}
#endif

}  // namespace exo
