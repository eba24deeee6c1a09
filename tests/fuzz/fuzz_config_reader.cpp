// libFuzzer target for the device-side reader (core/config): arbitrary bytes must never crash,
// hang, leak or trip a sanitizer, whatever the reader decides about them. Three paths per input:
//  1. the bytes as a file, checked with a public key (what the device does);
//  2. the bytes as a file without a key, so mutations reach migration, structure and limits;
//  3. the bytes as a JSON body, signed here and read back, so that arbitrary bodies reach the
//     full pipeline with a valid signature, then diffed against themselves.
// Invariants checked: a status other than Ok carries a message; Ok implies a config; a decoded
// config re-encodes to the very body it came from; the studio's own encoding of any object body
// is canonical and its signature verifies; a file diffed with itself has no changes.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "exo/config/canonical_json.hpp"
#include "exo/config/codec.hpp"
#include "exo/config/config_file.hpp"
#include "exo/config/diff.hpp"

namespace {

const exo::config::KeyPair& keys() {
  static const exo::config::KeyPair k = exo::config::generateKeyPair();
  return k;
}

void require(bool ok) {
  if (!ok) std::abort();
}

void checkResult(const exo::config::ReadResult& r) {
  require(r.ok() || !r.messages.empty());
  require(!r.ok() || r.config.has_value());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exo::config;
  const std::string text(reinterpret_cast<const char*>(data), size);

  ReadOptions with_key;
  with_key.public_key = &keys().public_key;
  with_key.firmware_version = exo::config::Version{1, 0, 0};
  checkResult(readConfigText(text, with_key));

  ReadOptions no_key;
  const ReadResult r = readConfigText(text, no_key);
  checkResult(r);
  if (r.config && r.migration_steps.empty()) {
    // The codec is lossless for every body the reader accepts: writing the decoded config gives
    // back the very body that was read (so re-exporting never changes a device's settings).
    require(canonicalCompact(toBody(*r.config)) == canonicalCompact(r.body));
  }

  nlohmann::json body;
  try {
    body = nlohmann::json::parse(text, nullptr, true, false);
  } catch (const std::exception&) {
    return 0;
  }
  std::string file;
  try {
    file = encodeBodyFile(body, &keys().secret_key);
  } catch (const std::invalid_argument&) {
    return 0;  // no canonical form (non-finite number, deep nesting, invalid UTF-8)
  }
  const ReadResult signed_back = readConfigText(file, with_key);
  checkResult(signed_back);
  require(signed_back.status != ReadStatus::ChecksumMismatch &&
          signed_back.status != ReadStatus::BadSignature &&
          signed_back.status != ReadStatus::Truncated &&
          signed_back.status != ReadStatus::Unsigned);
  // The studio's own encoding of an object body is always canonical and a device file.
  if (body.is_object()) require(signed_back.status != ReadStatus::Malformed);
  if (!signed_back.body.is_null()) {
    const ConfigDiff d = diffConfigs(signed_back, signed_back);
    require(d.same_body && d.changes.empty());
  }
  return 0;
}
