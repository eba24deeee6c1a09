#include "exo/config/key_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/common/file_target.hpp"

namespace exo::config {
namespace {

namespace fs = std::filesystem;
constexpr const char* kSecretTag = "exostudio-ed25519-secret-key ";
constexpr const char* kPublicTag = "exostudio-ed25519-public-key ";

[[noreturn]] void sysFail(const std::string& what, const std::string& path) {
  throw std::runtime_error("cannot " + what + " '" + path + "': " + std::strerror(errno));
}

// Like exo::writeFileAtomic, but the temporary file keeps mkstemp's mode 0600 (writeFileAtomic
// makes files 0644), so the secret never exists on disk readable by others.
void writeSecretAtomic(const std::string& path, const std::string& content) {
  const fs::path target(path);
  std::string tmpl =
      (target.parent_path() / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) sysFail("create a temporary file for", path);
  bool ok = ::fchmod(fd, 0600) == 0;
  std::size_t done = 0;
  while (ok && done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      ok = false;
    else
      done += static_cast<std::size_t>(n);
  }
  ok = ok && ::fsync(fd) == 0;
  const int saved = errno;
  ::close(fd);
  if (!ok || std::rename(tmpl.c_str(), path.c_str()) != 0) {
    const int saved2 = ok ? errno : saved;
    ::unlink(tmpl.c_str());
    errno = saved2;
    sysFail("write", path);
  }
}

std::string trimLine(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

KeyPaths keyPathsIn(const std::string& dir) {
  std::string d = dir;
  if (d.empty()) {
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    const char* home = std::getenv("HOME");
    if (xdg != nullptr && *xdg != '\0')
      d = std::string(xdg) + "/exostudio";
    else if (home != nullptr && *home != '\0')
      d = std::string(home) + "/.config/exostudio";
    else
      throw std::runtime_error(
          "no key directory: set XDG_CONFIG_HOME or HOME, or choose a key directory");
  }
  return {d, d + "/device-signing.key", d + "/device-signing.pub"};
}

bool isSigningKeyFile(const std::string& path) {
  try {
    const KeyPaths d = keyPathsIn();
    if (isSameFile(path, d.secret_path) || isSameFile(path, d.public_path)) return true;
  } catch (const std::runtime_error&) {
    // No default directory (neither XDG_CONFIG_HOME nor HOME): only the content tells.
  }
  std::ifstream in(path, std::ios::binary);
  char head[32] = {};
  in.read(head, sizeof head);
  const std::string start(head, static_cast<std::size_t>(in.gcount()));
  return start.rfind(kSecretTag, 0) == 0 || start.rfind(kPublicTag, 0) == 0;
}

void writeKeyPair(const KeyPaths& paths, const KeyPair& keys, bool force) {
  if (!force) {
    for (const auto& p : {paths.secret_path, paths.public_path})
      if (fs::exists(p))
        throw InputError("overwrite_keys", "key file '" + p +
                                               "' already exists; refusing to overwrite it "
                                               "(replacing the studio's key pair must be asked)");
  }
  std::error_code ec;
  fs::create_directories(paths.dir, ec);
  if (ec)
    throw std::runtime_error("cannot create key directory '" + paths.dir + "': " + ec.message());
  ::chmod(paths.dir.c_str(), 0700);
  writeSecretAtomic(
      paths.secret_path,
      kSecretTag + toHex(keys.secret_key.bytes.data(), keys.secret_key.bytes.size()) + "\n");
  writeFileAtomic(paths.public_path, formatPublicKeyFile(keys.public_key));
}

std::string formatPublicKeyFile(const PublicKey& key) {
  return kPublicTag + toHex(key.bytes.data(), key.bytes.size()) + "\n";
}

PublicKey loadPublicKey(const std::string& path) {
  std::string text;
  try {
    text = trimLine(readFile(path));
  } catch (const std::runtime_error& e) {  // the path is the user's input (D-BAD-DEV-4: exit 2)
    throw InputError("pubkey", e.what());
  }
  if (text.rfind(kPublicTag, 0) == 0) text = text.substr(std::strlen(kPublicTag));
  const auto raw = fromHex(text, 32);
  if (!raw)
    throw InputError("pubkey", "'" + path + "' is not an Exo Studio public key (expected a line '" +
                                   kPublicTag + "<64 hex digits>')");
  PublicKey key;
  std::memcpy(key.bytes.data(), raw->data(), key.bytes.size());
  return key;
}

SecretKey loadSecretKey(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) sysFail("read the signing key", path);
  if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%03o", static_cast<unsigned>(st.st_mode & 0777));
    throw InputError("key", "signing key '" + path + "' is readable by group or others (mode " +
                                mode + "); chmod 600 it");
  }
  std::string text = trimLine(readFile(path));
  if (text.rfind(kSecretTag, 0) != 0)
    throw InputError("key", "'" + path + "' is not an Exo Studio secret key");
  const auto raw = fromHex(text.substr(std::strlen(kSecretTag)), 64);
  if (!raw) throw InputError("key", "'" + path + "' holds a damaged secret key");
  SecretKey key;
  std::memcpy(key.bytes.data(), raw->data(), key.bytes.size());
  return key;
}

}  // namespace exo::config
