// SHA-256 and Ed25519 through libsodium, and the studio's key files (D-CONFIG-3).

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/config/crypto.hpp"
#include "exo/config/key_files.hpp"
#include "fixtures.hpp"

using namespace exo::config;
using namespace exo::project;

TEST(Crypto, Sha256MatchesTheFips180TestVector) {
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Crypto, SignatureVerifiesOnlyForTheSameMessageAndKey) {
  const auto& k = fixture::testKeys();
  const std::string sig = signHex("body", k.secret_key);
  EXPECT_EQ(sig.size(), 128u);
  EXPECT_TRUE(verifySignatureHex("body", sig, k.public_key));
  EXPECT_FALSE(verifySignatureHex("bodz", sig, k.public_key));
  EXPECT_FALSE(verifySignatureHex("body", sig, fixture::otherKeys().public_key));
  std::string flipped = sig;
  flipped[10] = flipped[10] == '0' ? '1' : '0';
  EXPECT_FALSE(verifySignatureHex("body", flipped, k.public_key));
  EXPECT_FALSE(verifySignatureHex("body", "zz", k.public_key));
  EXPECT_EQ(publicKeyOf(k.secret_key), k.public_key);
  EXPECT_EQ(keyId(k.public_key).size(), 16u);
  EXPECT_NE(keyId(k.public_key), keyId(fixture::otherKeys().public_key));
}

TEST(KeyFiles, KeygenWritesASecretKeyOnlyTheOwnerCanReadAndRefusesToOverwrite) {
  const std::string dir = fixture::freshDir("keys") + "/sub";
  const KeyPaths p = keyPathsIn(dir);
  writeKeyPair(p, fixture::testKeys(), false);
  struct stat st {};
  ASSERT_EQ(::stat(p.secret_path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ASSERT_EQ(::stat(p.public_path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  EXPECT_EQ(loadPublicKey(p.public_path), fixture::testKeys().public_key);
  EXPECT_EQ(publicKeyOf(loadSecretKey(p.secret_path)), fixture::testKeys().public_key);
  EXPECT_THROW(writeKeyPair(p, fixture::otherKeys(), false), exo::InputError);
  EXPECT_EQ(loadPublicKey(p.public_path), fixture::testKeys().public_key);  // untouched
  writeKeyPair(p, fixture::otherKeys(), true);
  EXPECT_EQ(loadPublicKey(p.public_path), fixture::otherKeys().public_key);
  ::chmod(p.secret_path.c_str(), 0644);
  EXPECT_THROW(loadSecretKey(p.secret_path), exo::InputError);
  exo::writeFileAtomic(p.public_path, "not a key\n");
  EXPECT_THROW(loadPublicKey(p.public_path), exo::InputError);
  std::filesystem::remove_all(std::filesystem::path(dir).parent_path());
}

TEST(KeyFiles, DefaultDirectoryFollowsXdgConfigHomeThenHome) {
  const char* old_home = std::getenv("HOME");
  const std::string saved_home = old_home != nullptr ? old_home : "";
  ::setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
  EXPECT_EQ(keyPathsIn().dir, "/tmp/xdg-test/exostudio");
  ::unsetenv("XDG_CONFIG_HOME");
  ::setenv("HOME", "/tmp/home-test", 1);
  EXPECT_EQ(keyPathsIn().secret_path, "/tmp/home-test/.config/exostudio/device-signing.key");
  ::setenv("HOME", saved_home.c_str(), 1);
}
