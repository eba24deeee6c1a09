#pragma once
// Where the studio's assets (presets, schema) are found, in this order:
//   1. the directory in the environment variable EXOSTUDIO_ASSETS,
//   2. <directory of the running executable>/../share/exostudio (the installed .deb layout),
//   3. the compile-time source-tree directory (EXOSTUDIO_ASSET_DIR, for the build tree),
//   4. the user's data directory (userDataDir(): the presets the user saved in the studio).
// Only existing directories are returned (docs/decisions.md D-TORQUE-8). A name found in an
// earlier directory wins, so a user's preset never shadows a seed preset (D-PRESET-1).

#include <string>
#include <vector>

namespace exo {

/// The studio's per-user data directory, found without Qt by the rules Qt's
/// QStandardPaths::AppDataLocation follows on Linux for organisation "ExoStudio" and
/// application "Exo Studio" (app/studio/main.cpp): $XDG_DATA_HOME/ExoStudio/Exo Studio, with
/// $XDG_DATA_HOME defaulting to $HOME/.local/share (an empty or relative value is ignored, as
/// the XDG rules say). The environment variable EXOSTUDIO_USER_DATA replaces it (tests). Empty
/// when neither HOME nor XDG_DATA_HOME is set. User presets are in <this>/presets.
std::string userDataDir();

/// The search path above; `compiled_dir` is item 3 (pass EXOSTUDIO_ASSET_DIR; may be empty).
std::vector<std::string> assetSearchPath(const std::string& compiled_dir);

#ifdef EXOSTUDIO_ASSET_DIR
/// The search path with this program's compile-time asset directory.
inline std::vector<std::string> defaultAssetSearchPath() {
  return assetSearchPath(EXOSTUDIO_ASSET_DIR);
}
#endif

}  // namespace exo
