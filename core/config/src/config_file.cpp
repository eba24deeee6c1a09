#include "exo/config/config_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "exo/common/atomic_file.hpp"
#include "exo/config/canonical_json.hpp"
#include "exo/config/codec.hpp"
#include "exo/config/schema.hpp"
#include "exo/config/validate.hpp"

namespace exo::config {
namespace {

using nlohmann::json;

constexpr int kMaxParseDepth = 64;

ReadResult fail(ReadResult r, ReadStatus status, std::string message) {
  r.status = status;
  r.messages.push_back(std::move(message));
  return r;
}

// Parses with a depth limit (the callback sees every nesting level while parsing).
json parseLimited(std::string_view text) {
  const json::parser_callback_t limit = [](int depth, json::parse_event_t, json&) {
    if (depth > kMaxParseDepth) throw std::invalid_argument("nesting deeper than 64 levels");
    return true;
  };
  return json::parse(text.begin(), text.end(), limit);
}

}  // namespace

std::string toString(ReadStatus s) {
  switch (s) {
    case ReadStatus::Ok:
      return "ok";
    case ReadStatus::Unreadable:
      return "unreadable";
    case ReadStatus::Truncated:
      return "truncated";
    case ReadStatus::Malformed:
      return "malformed";
    case ReadStatus::WrongVersion:
      return "wrong_version";
    case ReadStatus::ChecksumMismatch:
      return "checksum_mismatch";
    case ReadStatus::Unsigned:
      return "unsigned";
    case ReadStatus::BadSignature:
      return "bad_signature";
    case ReadStatus::InvalidContent:
      return "invalid_content";
    case ReadStatus::Unsafe:
      return "unsafe";
    case ReadStatus::FirmwareIncompatible:
      return "firmware_incompatible";
  }
  return "?";
}

std::string encodeBodyFile(const json& body, const SecretKey* secret) {
  const std::string compact = canonicalCompact(body);
  json file;
  file["body"] = body;
  file["format"] = kFormatName;
  file["sha256"] = sha256Hex(compact);
  if (secret != nullptr) {
    file["signature"] = {{"algorithm", "ed25519"},
                         {"key_id", keyId(publicKeyOf(*secret))},
                         {"value", signHex(compact, *secret)}};
  }
  return canonicalPretty(file);
}

std::string encodeConfigFile(const DeviceConfig& config, const SecretKey* secret) {
  return encodeBodyFile(toBody(config), secret);
}

void exportConfigFile(const std::string& path, const DeviceConfig& config,
                      const SecretKey& secret) {
  auto reasons = validateConfig(config);
  if (!reasons.empty()) throw UnsafeConfigError(std::move(reasons));
  writeFileAtomic(path, encodeConfigFile(config, &secret));
}

namespace {

// The stages of readConfigText. Each fills `r` and returns false when the file fails it, with
// r.status and the message set.
bool failed(ReadResult& r, ReadStatus status, std::string message) {
  r.status = status;
  r.messages.push_back(std::move(message));
  return false;
}

// The JSON text, the envelope ("format", "body", no other top-level field) and the version.
bool readEnvelope(std::string_view text, ReadResult& r, json& file) {
  if (text.empty()) return failed(r, ReadStatus::Truncated, "truncated: the file is empty");
  if (text.size() > kMaxFileBytes)
    return failed(r, ReadStatus::Malformed, "malformed: the file is larger than 1 MiB");
  try {
    file = parseLimited(text);
  } catch (const json::parse_error& e) {
    if (e.byte >= text.size())
      return failed(
          r, ReadStatus::Truncated,
          "truncated: the JSON text ends early (" + std::to_string(text.size()) + " bytes)");
    return failed(r, ReadStatus::Malformed, std::string("malformed: not JSON (") + e.what() + ")");
  } catch (const std::exception& e) {
    return failed(r, ReadStatus::Malformed, std::string("malformed: ") + e.what());
  }
  if (!file.is_object() || !file.contains("format") || file["format"] != kFormatName ||
      !file.contains("body") || !file["body"].is_object())
    return failed(r, ReadStatus::Malformed,
                  "malformed: not an Exo Studio device file (no \"format\": \"" +
                      std::string(kFormatName) + "\" with a \"body\" object)");
  for (auto it = file.begin(); it != file.end(); ++it)
    if (it.key() != "body" && it.key() != "format" && it.key() != "sha256" &&
        it.key() != "signature")
      return failed(r, ReadStatus::Malformed,
                    "malformed: unknown top-level field \"" + it.key() + "\"");
  const json& body = file["body"];
  r.file_version = bodyVersion(body);
  if (r.file_version < kOldestFormatVersion || r.file_version > kFormatVersion) {
    return failed(r, ReadStatus::WrongVersion,
                  "wrong version: format_version " + describeFormatVersion(body) +
                      "; this reader reads versions " + std::to_string(kOldestFormatVersion) +
                      " to " + std::to_string(kFormatVersion));
  }
  return true;
}

// The checksum over the compact canonical body (`compact`), and the text in canonical form.
bool checkIntegrity(std::string_view text, const json& file, ReadResult& r, std::string& compact) {
  if (!file.contains("sha256") || !file["sha256"].is_string())
    return failed(r, ReadStatus::Malformed, "malformed: no \"sha256\" checksum");
  r.sha256 = file["sha256"].get<std::string>();
  try {
    compact = canonicalCompact(file["body"]);
  } catch (const std::exception& e) {
    return failed(r, ReadStatus::Malformed, std::string("malformed: ") + e.what());
  }
  const std::string actual = sha256Hex(compact);
  if (actual != r.sha256)
    return failed(r, ReadStatus::ChecksumMismatch,
                  "checksum mismatch: the body's SHA-256 is " + actual + " but the file says " +
                      r.sha256 + " (corrupted or edited)");
  const std::string canonical = canonicalPretty(file);
  if (canonical != text) {
    if (canonical.size() > text.size() && canonical.compare(0, text.size(), text) == 0)
      return failed(r, ReadStatus::Truncated,
                    "truncated: the file stops " + std::to_string(canonical.size() - text.size()) +
                        " bytes early");
    std::size_t at = 0;
    while (at < canonical.size() && at < text.size() && canonical[at] == text[at]) ++at;
    return failed(
        r, ReadStatus::Malformed,
        "malformed: not in canonical form (first difference at byte " + std::to_string(at) + ")");
  }
  return true;
}

// The signature block, and with an installed key its key id and the signature itself.
bool checkSignature(const json& file, const std::string& compact, const ReadOptions& opt,
                    ReadResult& r) {
  if (!file.contains("signature"))
    return failed(r, ReadStatus::Unsigned, "unsigned: the file carries no signature");
  const json& sig = file["signature"];
  if (!sig.is_object() || !sig.contains("algorithm") || sig["algorithm"] != "ed25519" ||
      !sig.contains("value") || !sig["value"].is_string() || !sig.contains("key_id") ||
      !sig["key_id"].is_string())
    return failed(r, ReadStatus::BadSignature,
                  "bad signature: the signature block is not an Ed25519 signature");
  r.signed_file = true;
  r.key_id = sig["key_id"].get<std::string>();
  if (opt.public_key != nullptr) {
    const std::string expected_id = keyId(*opt.public_key);
    if (r.key_id != expected_id)
      return failed(r, ReadStatus::BadSignature,
                    "bad signature: signed with key " + r.key_id + ", not with the installed key " +
                        expected_id);
    if (!verifySignatureHex(compact, sig["value"].get<std::string>(), *opt.public_key))
      return failed(r, ReadStatus::BadSignature,
                    "bad signature: the Ed25519 signature does not verify with key " + expected_id);
    r.signature_checked = true;
  }
  return true;
}

// The content. The body must be of the version it says (D-BAD-DEV-2), every mismatch listed;
// then it is migrated, checked for structure and (when asked) for safety.
bool readContent(const json& body, const ReadOptions& opt, ReadResult& r) {
  if (const auto wrong = findVersionMismatches(body); !wrong.empty()) {
    r.status = ReadStatus::WrongVersion;
    for (const auto& w : wrong) r.messages.push_back("wrong version: " + w);
    return false;
  }
  Migration m;
  try {
    m = migrateBody(body);
  } catch (const std::exception& e) {
    return failed(r, ReadStatus::WrongVersion, std::string("wrong version: ") + e.what());
  }
  r.migration_steps = m.steps;
  r.body = m.body;
  const auto problems = validateBodyStructure(m.body);
  if (!problems.empty()) {
    r.status = ReadStatus::InvalidContent;
    for (const auto& p : problems) r.messages.push_back("invalid content: " + p);
    return false;
  }
  r.config = fromBody(m.body);
  if (opt.validate) {
    const auto reasons = validateConfig(*r.config);
    if (!reasons.empty()) {
      r.status = ReadStatus::Unsafe;
      for (const auto& p : reasons) r.messages.push_back("unsafe: " + p);
      return false;
    }
  }
  return true;
}

// The firmware the device runs within the file's range (when the reader says which it runs).
bool checkFirmware(const ReadOptions& opt, ReadResult& r) {
  if (!opt.firmware_version) return true;
  const DeviceIdentity& d = r.config->device;
  // Both passed the structural check, which uses the same parser (D-BAD-DEV-1).
  const auto lo = parseVersion(d.firmware_min_version);
  const auto hi = parseVersion(d.firmware_max_version);
  if (!lo || !hi || *opt.firmware_version < *lo || *opt.firmware_version > *hi)
    return failed(r, ReadStatus::FirmwareIncompatible,
                  "firmware incompatible: firmware " + toString(*opt.firmware_version) +
                      " is outside the file's range " + d.firmware_min_version + " to " +
                      d.firmware_max_version);
  return true;
}

}  // namespace

ReadResult readConfigText(std::string_view text, const ReadOptions& opt) {
  ReadResult r;
  try {
    json file;
    std::string compact;
    if (readEnvelope(text, r, file) && checkIntegrity(text, file, r, compact) &&
        checkSignature(file, compact, opt, r) && readContent(file["body"], opt, r) &&
        checkFirmware(opt, r))
      r.status = ReadStatus::Ok;
    return r;
  } catch (const std::exception& e) {
    // Defensive: every step above reports its own status; nothing should reach here.
    return fail(r, ReadStatus::Malformed, std::string("malformed: ") + e.what());
  }
}

ReadResult readConfigFile(const std::string& path, const ReadOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::ifstream in;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_regular_file(st)) in.open(path, std::ios::binary);
  if (!in.is_open() || !in) {
    // Say what is there instead (D-BAD-DEV-4): every reader of device files comes through here.
    const std::string what = fs::is_directory(st)      ? "it is a directory, not a device file"
                             : !fs::exists(st)         ? "no such file"
                             : fs::is_regular_file(st) ? "it cannot be opened (permissions?)"
                                                       : "it is not a regular file";
    ReadResult r;
    return fail(r, ReadStatus::Unreadable, "unreadable: '" + path + "': " + what);
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return readConfigText(ss.str(), options);
}

}  // namespace exo::config
