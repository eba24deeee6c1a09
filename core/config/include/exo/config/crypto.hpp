#pragma once
// SHA-256 checksums and Ed25519 signatures of device files (libsodium, linked privately).
// The studio signs with its secret key; the device holds only the public key
// (docs/decisions.md D-CONFIG-3). Hex is lower case.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace exo::config {

struct PublicKey {
  std::array<std::uint8_t, 32> bytes{};
  bool operator==(const PublicKey&) const = default;
};
struct SecretKey {
  std::array<std::uint8_t, 64> bytes{};  ///< libsodium's Ed25519 secret key (seed + public key)
};
struct KeyPair {
  PublicKey public_key;
  SecretKey secret_key;
};

/// A fresh key pair from the system's random source.
KeyPair generateKeyPair();

/// The public half of a secret key.
PublicKey publicKeyOf(const SecretKey& secret);

/// SHA-256 of `data` as 64 hex characters.
std::string sha256Hex(std::string_view data);

/// Ed25519 detached signature of `message` as 128 hex characters.
std::string signHex(std::string_view message, const SecretKey& secret);

/// True when `signature_hex` is a valid signature of `message` by `key` (false for malformed hex).
bool verifySignatureHex(std::string_view message, std::string_view signature_hex,
                        const PublicKey& key);

/// A short fingerprint of the key: the first 16 hex characters of SHA-256 over its 32 bytes.
std::string keyId(const PublicKey& key);

std::string toHex(const std::uint8_t* data, std::size_t size);
/// Bytes of an even-length lower- or upper-case hex string of exactly `size` bytes, or empty.
std::optional<std::string> fromHex(std::string_view hex, std::size_t size);

}  // namespace exo::config
