#pragma once
// The studio's signing key pair on disk (docs/decisions.md D-CONFIG-3).
//   <dir>/device-signing.key  "exostudio-ed25519-secret-key <128 hex>\n", mode 0600
//   <dir>/device-signing.pub  "exostudio-ed25519-public-key <64 hex>\n", mode 0644 (goes on the
//   device)
// <dir> defaults to $XDG_CONFIG_HOME/exostudio, else ~/.config/exostudio (created with mode 0700).

#include <optional>
#include <string>

#include "exo/config/crypto.hpp"

namespace exo::config {

struct KeyPaths {
  std::string dir;
  std::string secret_path;
  std::string public_path;
};

/// The key files in `dir`, or in the default directory when `dir` is empty. Throws
/// std::runtime_error when neither XDG_CONFIG_HOME nor HOME is set.
KeyPaths keyPathsIn(const std::string& dir = {});

/// Writes both files of `keys` into paths.dir (created if missing). Refuses with InputError when
/// either file exists and `force` is false. The secret key file is created with mode 0600 before
/// any byte is written, then renamed into place (atomic).
void writeKeyPair(const KeyPaths& paths, const KeyPair& keys, bool force);

/// Reads a public key file (or a bare 64-hex-character line). Throws InputError naming the path
/// when it cannot be read (missing, a directory) or its content is not a public key.
PublicKey loadPublicKey(const std::string& path);

/// Reads a secret key file. Refuses (InputError) a file readable by group or others, like ssh.
SecretKey loadSecretKey(const std::string& path);

/// True when `path` names one of the default key files (keyPathsIn()), or an existing file that
/// holds a key (its first line starts with a key file's tag): no command but `keygen --force`
/// may write onto it (docs/decisions.md D-BAD-OUT-4).
bool isSigningKeyFile(const std::string& path);

/// The text of a public key file.
std::string formatPublicKeyFile(const PublicKey& key);

}  // namespace exo::config
