// Diff by meaning (D-CONFIG-8).

#include <gtest/gtest.h>

#include "exo/common/atomic_file.hpp"
#include "exo/config/codec.hpp"
#include "exo/config/diff.hpp"
#include "fixtures.hpp"

using namespace exo::config;
using namespace exo::project;
using nlohmann::json;

namespace {
ReadResult readText(const std::string& text) {
  ReadOptions o;
  o.validate = false;
  return readConfigText(text, o);
}
const FieldChange* find(const ConfigDiff& d, const std::string& path) {
  for (const auto& c : d.changes)
    if (c.path == path) return &c;
  return nullptr;
}
}  // namespace

TEST(Diff, ChangedValuesAreShownWithUnitsOldAndNew) {
  const auto& k = fixture::testKeys().secret_key;
  const ReadResult a = readText(encodeConfigFile(fixture::sampleSemiActive(120.0), &k));
  const ReadResult b = readText(encodeConfigFile(fixture::sampleSemiActive(110.0), &k));
  const ConfigDiff d = diffConfigs(a, b);
  EXPECT_FALSE(d.same_body);
  const FieldChange* beta = find(d, "pata.beta_rad");
  ASSERT_NE(beta, nullptr);
  EXPECT_EQ(beta->unit, "rad");
  // beta solved on the motorised model: 2.85 deg for 120 deg, 12.69 deg for 110 deg.
  EXPECT_EQ(beta->text.rfind("2.85", 0), 0u) << beta->text;
  EXPECT_NE(beta->text.find(" -> 12.69"), std::string::npos) << beta->text;
  EXPECT_NE(beta->text.find(" deg (+9.84"), std::string::npos) << beta->text;
  const FieldChange* nut = find(d, "levels[level=2].nut_travel_m");
  ASSERT_NE(nut, nullptr);
  EXPECT_NE(nut->text.find(" mm (-"), std::string::npos)
      << nut->text;  // more wire path at larger beta
  EXPECT_NE(find(d, "levels[level=2].motor_target_counts"), nullptr);
  // Same wearer: the low level stays tau_d (within 0.1 %, the model's peak grid); the medium
  // level's torque moves with the force arm at the new beta.
  if (const FieldChange* low = find(d, "levels[level=1].peak_torque_Nm")) {
    EXPECT_NEAR(low->new_value.get<double>(), low->old_value.get<double>(),
                1e-3 * low->old_value.get<double>());
  }
  EXPECT_EQ(find(d, "wearer.height_m"), nullptr);
}

TEST(Diff, AddedAndRemovedLevelsAreReportedAsWholeLevels) {
  const auto& k = fixture::testKeys().secret_key;
  json b = toBody(fixture::sampleSemiActive());
  const std::string full = encodeBodyFile(b, &k);
  b["levels"].erase(2);  // structurally invalid on a device, still diffable
  const ConfigDiff d = diffConfigs(readText(full), readText(encodeBodyFile(b, &k)));
  ASSERT_EQ(d.changes.size(), 1u) << d.changes.size();
  EXPECT_EQ(d.changes[0].path, "levels[level=3]");
  EXPECT_EQ(d.changes[0].kind, FieldChange::Kind::Removed);
  const ConfigDiff back = diffConfigs(readText(encodeBodyFile(b, &k)), readText(full));
  ASSERT_EQ(back.changes.size(), 1u);
  EXPECT_EQ(back.changes[0].kind, FieldChange::Kind::Added);
}

TEST(Diff, ASignatureOnlyChangeIsReportedAsSuch) {
  const DeviceConfig c = fixture::sampleSemiActive();
  const ReadResult a = readText(encodeConfigFile(c, &fixture::testKeys().secret_key));
  const ReadResult b = readText(encodeConfigFile(c, &fixture::otherKeys().secret_key));
  const ConfigDiff d = diffConfigs(a, b);
  EXPECT_TRUE(d.same_body);
  EXPECT_TRUE(d.signatureOnly());
  const ConfigDiff same = diffConfigs(a, a);
  EXPECT_TRUE(same.same_body);
  EXPECT_FALSE(same.signatureOnly());
}

TEST(Diff, VersionOneAndVersionTwoOfTheSameSettingsMeanTheSame) {
  const DeviceConfig c = fixture::sampleSemiActive();
  json v1 = toBody(c);
  v1["format_version"] = 1;
  v1["mechanism"].erase("encoder_counts_per_turn");
  for (json* e : {&v1["levels"][0], &v1["levels"][1], &v1["levels"][2], &v1["free_mode"]}) {
    (*e)["motor_target_turns"] =
        static_cast<double>((*e)["motor_target_counts"].get<std::int64_t>()) / 4096.0;
    e->erase("motor_target_counts");
  }
  const auto& k = fixture::testKeys().secret_key;
  const ConfigDiff d =
      diffConfigs(readText(encodeBodyFile(v1, &k)), readText(encodeConfigFile(c, &k)));
  EXPECT_TRUE(d.same_body);
  EXPECT_TRUE(d.version_changed);
  EXPECT_FALSE(d.signatureOnly());
}

TEST(Diff, PassiveSettingsDiffInDisplayUnits) {
  DeviceConfig a = fixture::samplePulley();
  DeviceConfig b = a;
  b.settings->pretension_m = 0.035;
  b.settings->beta_slot = 7;
  const auto& k = fixture::testKeys().secret_key;
  const ConfigDiff d =
      diffConfigs(readText(encodeConfigFile(a, &k)), readText(encodeConfigFile(b, &k)));
  ASSERT_EQ(d.changes.size(), 2u);
  EXPECT_EQ(find(d, "settings.pretension_m")->text, "30 -> 35 mm (+5)");
  EXPECT_EQ(find(d, "settings.beta_slot")->text, "6 -> 7 (+1)");
}
