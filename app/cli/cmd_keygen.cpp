// exostudio-cli keygen: the studio's Ed25519 key pair for signing device files
// (docs/decisions.md D-CONFIG-3). The public key goes on the device.

#include <iostream>

#include "command.hpp"
#include "exo/config/crypto.hpp"
#include "exo/config/key_files.hpp"
#include "field_flags.hpp"
#include "output.hpp"

namespace exo::cli {
namespace {

struct KeygenFlags {
  std::string dir;
  bool force = false;
  OutputFlags out;
};

void runKeygen(const KeygenFlags& f) {
  using namespace exo::config;
  const KeyPaths paths = keyPathsForCli(f.dir, "--dir");
  const KeyPair keys = generateKeyPair();
  writeKeyPair(paths, keys, f.force);
  const std::string id = keyId(keys.public_key);
  if (f.out.json) {
    printJson({{"command", "keygen"},
               {"inputs",
                {{"dir", f.dir.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.dir)},
                 {"force", f.force}}},
               {"dir", paths.dir},
               {"secret_key_path", paths.secret_path},
               {"public_key_path", paths.public_path},
               {"key_id", id}});
    return;
  }
  std::cout << "Created the studio's signing key pair (key id " << id << ")\n"
            << "  secret key (keep it, mode 0600): " << paths.secret_path << "\n"
            << "  public key (install it on the device): " << paths.public_path << "\n";
}

void registerKeygen(CLI::App& app) {
  static KeygenFlags flags;
  auto* cmd =
      app.add_subcommand("keygen", "Create the studio's Ed25519 key pair for signing device files");
  cmd->add_option("--dir", flags.dir,
                  "Key directory (default $XDG_CONFIG_HOME/exostudio or ~/.config/exostudio)");
  cmd->add_flag("--force", flags.force,
                "Replace an existing key pair (files signed with the old key stop verifying)");
  cmd->add_flag("--json", flags.out.json, "Print one JSON object instead of text");
  cmd->callback([] { runKeygen(flags); });
}

}  // namespace
EXO_CLI_COMMAND(keygen, registerKeygen);
}  // namespace exo::cli
