// The signed file: round trip, and a distinct refusal for each way a file can be wrong
// (D-CONFIG-6). Each bad file is made here from a good one.

#include <gtest/gtest.h>

#include <algorithm>

#include "exo/common/check.hpp"
#include "exo/config/canonical_json.hpp"
#include "exo/config/codec.hpp"
#include "exo/config/config_file.hpp"
#include "fixtures.hpp"

using namespace exo::config;
using namespace exo::project;
using nlohmann::json;

namespace {

ReadResult readWithKey(const std::string& text,
                       const PublicKey& key = fixture::testKeys().public_key,
                       std::optional<std::string> firmware = std::nullopt) {
  ReadOptions o;
  o.public_key = &key;
  if (firmware) o.firmware_version = parseVersionOrThrow(*firmware, "firmware");
  return readConfigText(text, o);
}

std::string goodFile() {
  return encodeConfigFile(fixture::sampleSemiActive(), &fixture::testKeys().secret_key);
}

// A version-1 body of the same configuration: motor targets in motor turns, no encoder
// resolution (D-CONFIG-1).
json versionOneBody(const DeviceConfig& c) {
  json b = toBody(c);
  b["format_version"] = 1;
  b["mechanism"].erase("encoder_counts_per_turn");
  auto toTurns = [](json& e) {
    e["motor_target_turns"] =
        static_cast<double>(e["motor_target_counts"].get<std::int64_t>()) / 4096.0;
    e.erase("motor_target_counts");
  };
  for (auto& l : b["levels"]) toTurns(l);
  toTurns(b["free_mode"]);
  return b;
}

std::string firstMessage(const ReadResult& r) {
  return r.messages.empty() ? "" : r.messages.front();
}

}  // namespace

TEST(ConfigFile, RoundTripGivesTheSameConfigurationForEveryKind) {
  for (const DeviceConfig& c :
       {fixture::sampleSemiActive(), fixture::samplePulley(), fixture::sampleSpringCam()}) {
    const std::string text = encodeConfigFile(c, &fixture::testKeys().secret_key);
    const ReadResult r = readWithKey(text);
    ASSERT_TRUE(r.ok()) << firstMessage(r);
    EXPECT_TRUE(r.signature_checked);
    EXPECT_EQ(*r.config, c);
    EXPECT_EQ(r.file_version, kFormatVersion);
    EXPECT_EQ(encodeConfigFile(*r.config, &fixture::testKeys().secret_key),
              text);  // byte-identical
  }
}

TEST(ConfigFile, ChecksumAndSignatureAreOverTheCompactCanonicalBody) {
  const json f = json::parse(goodFile());
  const std::string compact = canonicalCompact(f["body"]);
  EXPECT_EQ(f["sha256"], sha256Hex(compact));
  EXPECT_TRUE(verifySignatureHex(compact, f["signature"]["value"].get<std::string>(),
                                 fixture::testKeys().public_key));
  EXPECT_EQ(f["signature"]["key_id"], keyId(fixture::testKeys().public_key));
}

TEST(ConfigFile, TamperedValueIsAChecksumMismatch) {
  std::string text = goodFile();
  const auto at = text.find("\"peak_torque_Nm\": 8.07490679");  // the high level
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 28, "\"peak_torque_Nm\": 18.0749068");  // still canonical, one digit more
  const ReadResult r = readWithKey(text);
  EXPECT_EQ(r.status, ReadStatus::ChecksumMismatch);
  EXPECT_NE(firstMessage(r).find("checksum mismatch"), std::string::npos);
}

TEST(ConfigFile, TamperedValueWithARecomputedChecksumFailsTheSignature) {
  json f = json::parse(goodFile());
  f["body"]["limits"]["max_assist_torque_Nm"] = 30.0;
  f["sha256"] = sha256Hex(canonicalCompact(f["body"]));
  const ReadResult r = readWithKey(canonicalPretty(f));
  EXPECT_EQ(r.status, ReadStatus::BadSignature);
  EXPECT_NE(firstMessage(r).find("does not verify"), std::string::npos);
}

TEST(ConfigFile, TruncatedFilesAreReportedAsTruncated) {
  const std::string text = goodFile();
  for (std::size_t keep :
       {std::size_t{0}, std::size_t{1}, text.size() / 2, text.size() - 3, text.size() - 1}) {
    const ReadResult r = readWithKey(text.substr(0, keep));
    EXPECT_EQ(r.status, ReadStatus::Truncated) << keep << ": " << firstMessage(r);
    EXPECT_NE(firstMessage(r).find("truncated"), std::string::npos);
  }
}

TEST(ConfigFile, WrongVersionsAreRefusedAsSuch) {
  for (const json& v : {json(3), json(0), json("2"), json(2.5), json(nullptr)}) {
    json b = toBody(fixture::sampleSemiActive());
    b["format_version"] = v;
    const ReadResult r = readWithKey(encodeBodyFile(b, &fixture::testKeys().secret_key));
    EXPECT_EQ(r.status, ReadStatus::WrongVersion) << v.dump();
    EXPECT_NE(firstMessage(r).find("reads versions 1 to 2"), std::string::npos);
  }
}

TEST(ConfigFile, UnsignedAndWronglySignedFilesAreRefusedDistinctly) {
  const DeviceConfig c = fixture::sampleSemiActive();
  const ReadResult u = readWithKey(encodeConfigFile(c, nullptr));
  EXPECT_EQ(u.status, ReadStatus::Unsigned);
  EXPECT_NE(firstMessage(u).find("no signature"), std::string::npos);

  const ReadResult w = readWithKey(encodeConfigFile(c, &fixture::otherKeys().secret_key));
  EXPECT_EQ(w.status, ReadStatus::BadSignature);
  EXPECT_NE(firstMessage(w).find("not with the installed key"), std::string::npos);

  // The right key id but a signature by another key (a forged key id).
  json f = json::parse(encodeConfigFile(c, &fixture::otherKeys().secret_key));
  f["signature"]["key_id"] = keyId(fixture::testKeys().public_key);
  const ReadResult forged = readWithKey(canonicalPretty(f));
  EXPECT_EQ(forged.status, ReadStatus::BadSignature);
  EXPECT_NE(firstMessage(forged).find("does not verify"), std::string::npos);
}

TEST(ConfigFile, MalformedFilesAreRefusedAsMalformed) {
  const std::string good = goodFile();
  const json f = json::parse(good);
  for (const std::string& text :
       {std::string("hello"), std::string("[1, 2]"), f.dump(4),  // not canonical
        std::string(R"({"format": "other", "body": {}})"),
        good.substr(0, good.size() - 2) + ",\"x\": 1}\n"}) {
    const ReadResult r = readWithKey(text);
    EXPECT_EQ(r.status, ReadStatus::Malformed) << text.substr(0, 30) << ": " << firstMessage(r);
  }
  // A digit more than the canonical precision: same checksum after rounding, but refused.
  std::string longer = good;
  const auto at = longer.find("\"peak_torque_Nm\": 8.07490679");
  ASSERT_NE(at, std::string::npos);
  longer.insert(at + 28, "0001");
  EXPECT_EQ(readWithKey(longer).status, ReadStatus::Malformed);
  EXPECT_NE(firstMessage(readWithKey(longer)).find("not in canonical form"), std::string::npos);
}

TEST(ConfigFile, SignedButStructurallyInvalidContentListsEveryProblem) {
  json b = toBody(fixture::sampleSemiActive());
  b["controller"].erase("kp_A_per_rad");
  b["wearer"]["mass_kg"] = 500.0;
  const ReadResult r = readWithKey(encodeBodyFile(b, &fixture::testKeys().secret_key));
  EXPECT_EQ(r.status, ReadStatus::InvalidContent);
  EXPECT_EQ(r.messages.size(), 2u) << ::testing::PrintToString(r.messages);
}

TEST(ConfigFile, SignedButUnsafeContentIsRefusedWithEveryReason) {
  DeviceConfig c = fixture::sampleSemiActive();
  c.limits.max_assist_torque_Nm = 7.0;
  c.limits.max_spring_extension_m = 0.030;
  const ReadResult r = readWithKey(encodeConfigFile(c, &fixture::testKeys().secret_key));
  EXPECT_EQ(r.status, ReadStatus::Unsafe);
  // 2 torques (medium 7.16, high 8.07 N m), 3 extensions (41.5, 47.5, 53.5 mm)
  EXPECT_EQ(r.messages.size(), 5u) << ::testing::PrintToString(r.messages);
}

TEST(ConfigFile, FirmwareOutsideTheFilesRangeIsRefused) {
  EXPECT_TRUE(readWithKey(goodFile(), fixture::testKeys().public_key, "1.4.2").ok());
  const ReadResult r = readWithKey(goodFile(), fixture::testKeys().public_key, "2.0.0");
  EXPECT_EQ(r.status, ReadStatus::FirmwareIncompatible);
  EXPECT_NE(firstMessage(r).find("outside the file's range 1.0.0 to 1.999.999"), std::string::npos);
}

TEST(ConfigFile, VersionOneFilesAreMigratedToCounts) {
  const DeviceConfig c = fixture::sampleSemiActive();
  const ReadResult r =
      readWithKey(encodeBodyFile(versionOneBody(c), &fixture::testKeys().secret_key));
  ASSERT_TRUE(r.ok()) << firstMessage(r);
  EXPECT_EQ(r.file_version, 1);
  EXPECT_EQ(r.migration_steps.size(), 6u);  // 3 levels, free mode, encoder, version
  // Turns are stored with 9 significant digits (0.01 count at 10^4 turns), so rounding to the
  // nearest count gives back the original counts.
  EXPECT_EQ(*r.config, c);
  // A version-1 file whose level lacks the turns is invalid content, not a crash.
  json b = versionOneBody(c);
  b["levels"][0].erase("motor_target_turns");
  const ReadResult bad = readWithKey(encodeBodyFile(b, &fixture::testKeys().secret_key));
  EXPECT_EQ(bad.status, ReadStatus::InvalidContent);
  EXPECT_NE(firstMessage(bad).find("levels[0].motor_target_counts: missing"), std::string::npos);
}

TEST(ConfigFile, MigrationRoundsFractionalTurnsToTheNearestCount) {
  json b = versionOneBody(fixture::sampleSemiActive());
  // Version 1 meant HIT-SASE's drive: 4096 quadrature counts per motor turn (D-CONFIG-12).
  b["free_mode"]["motor_target_turns"] = -13769.7588;   // x 4096 = -56400932.04
  b["levels"][0]["motor_target_turns"] = 1000.000122;   // x 4096 = 4096000.4997
  b["levels"][1]["motor_target_turns"] = 1000.0001226;  // x 4096 = 4096000.5022
  const Migration m = migrateBody(b);
  EXPECT_EQ(m.body["free_mode"]["motor_target_counts"], -56400932);
  EXPECT_EQ(m.body["levels"][0]["motor_target_counts"], 4096000);
  EXPECT_EQ(m.body["levels"][1]["motor_target_counts"], 4096001);
  EXPECT_EQ(m.body["mechanism"]["encoder_counts_per_turn"], 4096);
  EXPECT_EQ(m.body["format_version"], 2);
  EXPECT_NE(std::find(m.steps.begin(), m.steps.end(),
                      "mechanism.encoder_counts_per_turn = 4096 (implied by version 1)"),
            m.steps.end());
}

TEST(ConfigFile, MissingFileIsUnreadable) {
  ReadOptions o;
  EXPECT_EQ(readConfigFile("/nonexistent/dir/file.json", o).status, ReadStatus::Unreadable);
  EXPECT_EQ(readConfigFile(fixture::freshDir("a_directory"), o).status, ReadStatus::Unreadable);
}

TEST(ConfigFile, ADirectoryIsSaidToBeADirectory) {  // #9
  ReadOptions o;
  const ReadResult r = readConfigFile(fixture::freshDir("a_directory"), o);
  EXPECT_EQ(r.status, ReadStatus::Unreadable);
  EXPECT_NE(firstMessage(r).find("it is a directory, not a device file"), std::string::npos)
      << firstMessage(r);
  EXPECT_NE(firstMessage(readConfigFile("/nonexistent/dir/file.json", o)).find("no such file"),
            std::string::npos);
}

TEST(ConfigFile, AnOutOfRangeFormatVersionIsShownAsWritten) {  // #9
  const std::pair<json, std::string> cases[] = {
      {json(std::int64_t{4294967298}), "format_version 4294967298;"},
      {json(-1), "format_version -1;"},
      {json("2"), "format_version not an integer ('\"2\"');"},
  };
  for (const auto& [v, text] : cases) {
    json b = toBody(fixture::sampleSemiActive());
    b["format_version"] = v;
    const ReadResult r = readWithKey(encodeBodyFile(b, &fixture::testKeys().secret_key));
    EXPECT_EQ(r.status, ReadStatus::WrongVersion);
    EXPECT_NE(firstMessage(r).find(text), std::string::npos) << firstMessage(r);
  }
  json b = toBody(fixture::sampleSemiActive());
  b.erase("format_version");
  EXPECT_NE(firstMessage(readWithKey(encodeBodyFile(b, &fixture::testKeys().secret_key)))
                .find("format_version missing;"),
            std::string::npos);
}

TEST(ConfigFile, ABodyOfAnotherVersionThanItSaysIsRefusedWithEveryMismatch) {  // #9
  // Version 1 said, version 2 body (counts, encoder resolution), correctly re-signed.
  json b = toBody(fixture::sampleSemiActive());
  b["format_version"] = 1;
  const ReadResult r = readWithKey(encodeBodyFile(b, &fixture::testKeys().secret_key));
  EXPECT_EQ(r.status, ReadStatus::WrongVersion);
  ASSERT_EQ(r.messages.size(), 5u);  // 3 levels, free mode, encoder resolution
  EXPECT_EQ(r.messages[0],
            "wrong version: format_version is 1 but levels[0].motor_target_counts is a version 2 "
            "field (version 1 stores motor_target_turns)");
  EXPECT_EQ(r.messages[4],
            "wrong version: format_version is 1 but mechanism.encoder_counts_per_turn is a "
            "version 2 field (version 1 implies 4096 counts per motor turn)");
  // And the other way: version 2 said, a version-1 level.
  json b2 = toBody(fixture::sampleSemiActive());
  b2["free_mode"]["motor_target_turns"] = 1.0;
  const ReadResult r2 = readWithKey(encodeBodyFile(b2, &fixture::testKeys().secret_key));
  EXPECT_EQ(r2.status, ReadStatus::WrongVersion);
  EXPECT_EQ(firstMessage(r2),
            "wrong version: format_version is 2 but free_mode.motor_target_turns is a version 1 "
            "field (version 2 stores motor_target_counts)");
  EXPECT_THROW(migrateBody(b), exo::InputError);
}
