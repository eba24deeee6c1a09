#include "exo/config/crypto.hpp"

#include <sodium.h>

#include <stdexcept>

namespace exo::config {
namespace {
void ensureSodium() {
  static const int rc = sodium_init();  // thread-safe static init; 1 = already initialised
  if (rc < 0) throw std::runtime_error("libsodium could not be initialised");
}
const unsigned char* bytesOf(std::string_view s) {
  return reinterpret_cast<const unsigned char*>(s.data());
}
}  // namespace

KeyPair generateKeyPair() {
  ensureSodium();
  KeyPair kp;
  crypto_sign_ed25519_keypair(kp.public_key.bytes.data(), kp.secret_key.bytes.data());
  return kp;
}

PublicKey publicKeyOf(const SecretKey& secret) {
  ensureSodium();
  PublicKey pk;
  crypto_sign_ed25519_sk_to_pk(pk.bytes.data(), secret.bytes.data());
  return pk;
}

std::string sha256Hex(std::string_view data) {
  ensureSodium();
  unsigned char digest[crypto_hash_sha256_BYTES];
  crypto_hash_sha256(digest, bytesOf(data), data.size());
  return toHex(digest, sizeof digest);
}

std::string signHex(std::string_view message, const SecretKey& secret) {
  ensureSodium();
  unsigned char sig[crypto_sign_ed25519_BYTES];
  crypto_sign_ed25519_detached(sig, nullptr, bytesOf(message), message.size(), secret.bytes.data());
  return toHex(sig, sizeof sig);
}

bool verifySignatureHex(std::string_view message, std::string_view signature_hex,
                        const PublicKey& key) {
  ensureSodium();
  const auto sig = fromHex(signature_hex, crypto_sign_ed25519_BYTES);
  if (!sig) return false;
  return crypto_sign_ed25519_verify_detached(bytesOf(*sig), bytesOf(message), message.size(),
                                             key.bytes.data()) == 0;
}

std::string keyId(const PublicKey& key) {
  const std::string_view raw(reinterpret_cast<const char*>(key.bytes.data()), key.bytes.size());
  return sha256Hex(raw).substr(0, 16);
}

std::string toHex(const std::uint8_t* data, std::size_t size) {
  static const char digits[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * size);
  for (std::size_t i = 0; i < size; ++i) {
    out += digits[data[i] >> 4];
    out += digits[data[i] & 0x0f];
  }
  return out;
}

std::optional<std::string> fromHex(std::string_view hex, std::size_t size) {
  if (hex.size() != 2 * size) return std::nullopt;
  auto nibble = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  std::string out(size, '\0');
  for (std::size_t i = 0; i < size; ++i) {
    const int hi = nibble(hex[2 * i]), lo = nibble(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out[i] = static_cast<char>((hi << 4) | lo);
  }
  return out;
}

}  // namespace exo::config
