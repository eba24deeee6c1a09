// The layout metadata is the one source of the schema, the structural check and the codec's
// keys (D-CONFIG-4). These tests keep assets/schema/device-config.schema.json, the metadata and
// the code that writes bodies in step.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/config/canonical_json.hpp"
#include "exo/config/codec.hpp"
#include "exo/config/schema.hpp"
#include "fixtures.hpp"

using namespace exo::config;
using namespace exo::project;
using nlohmann::json;

namespace {

void leaves(const json& v, const std::string& path, std::set<std::string>& out) {
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it)
      leaves(it.value(), path.empty() ? it.key() : path + "." + it.key(), out);
  } else if (v.is_array()) {
    for (const auto& e : v) leaves(e, path, out);
  } else {
    out.insert(path);
  }
}

std::set<std::string> asSet(const std::vector<std::string>& v) {
  return {v.begin(), v.end()};
}

}  // namespace

TEST(Schema, CommittedSchemaFileEqualsTheOneGeneratedFromTheMetadata) {
  const std::string committed_path =
      std::string(EXOSTUDIO_ASSET_DIR) + "/schema/device-config.schema.json";
  const std::string generated = canonicalPretty(generateJsonSchema());
  std::string committed;
  try {
    committed = exo::readFile(committed_path);
  } catch (const std::exception&) {
    committed.clear();  // reported below with the command that creates it
  }
  if (committed != generated) {
    // In the working directory, not a scratch one: this process removes its scratch
    // directories when it exits, and the hint must still name a file then.
    const std::string out =
        (std::filesystem::current_path() / "device-config.schema.generated.json").string();
    exo::writeFileAtomic(out, generated);
    FAIL() << "the schema is out of date: regenerate it with\n  cp " << out << " "
           << committed_path;
  }
}

TEST(Schema, BodiesTheCodeWritesHaveExactlyTheMetadataKeysForEachKind) {
  DeviceConfig with_tool = fixture::sampleSemiActive();  // every optional key written
  with_tool.wearer.target_tool_mass_kg = 2.3;
  with_tool.wearer.target_device_parts = {{exo::ArmSegment::kUpperArm, 0.08, 0.13}};
  const std::pair<DeviceConfig, unsigned> cases[] = {
      {with_tool, kSemiActive},
      {fixture::samplePulley(), kPassivePulley},
      {fixture::sampleSpringCam(), kPassiveSpringCam}};
  for (const auto& [config, kind] : cases) {
    std::set<std::string> written;
    leaves(toBody(config), "", written);
    EXPECT_EQ(written, asSet(layoutLeafPaths(kind))) << toString(config.device.kind);
    EXPECT_TRUE(validateBodyStructure(toBody(config)).empty()) << toString(config.device.kind);
  }
  // Without the tool-inclusive target the key is absent, and the body is still whole.
  EXPECT_FALSE(toBody(fixture::sampleSemiActive())["wearer"].contains("target_tool_mass_kg"));
  EXPECT_TRUE(validateBodyStructure(toBody(fixture::sampleSemiActive())).empty());
}

TEST(Schema, GeneratedSchemaCarriesUnitsRangesAndKindRules) {
  const json s = generateJsonSchema();
  const json& body = s["properties"]["body"];
  const json& torque = body["properties"]["levels"]["items"]["properties"]["peak_torque_Nm"];
  EXPECT_EQ(torque["type"], "number");
  EXPECT_EQ(torque["x-unit"], "N m");
  EXPECT_EQ(body["properties"]["levels"]["items"]["properties"]["motor_target_counts"]["type"],
            "integer");
  EXPECT_EQ(body["properties"]["limits"]["properties"]["max_flexion_rad"]["maximum"].get<double>(),
            exo::degToRad(170.0));
  EXPECT_EQ(s["allOf"].size(), 3u);
  EXPECT_EQ(body["additionalProperties"], false);
  // Top-level "required" has only what every kind carries.
  const auto req = body["required"].get<std::vector<std::string>>();
  EXPECT_EQ(asSet(req), (std::set<std::string>{"device", "format_version", "limits",
                                               "studio_version", "wearer"}));
}

TEST(Schema, StructuralCheckListsEveryProblemWithItsPath) {
  json b = toBody(fixture::sampleSemiActive());
  b["levels"][1].erase("peak_torque_Nm");       // missing
  b["levels"][2]["motor_target_counts"] = 1.5;  // not an integer
  b["wearer"]["height_m"] = 3.0;                // out of range
  b["controller"]["surprise"] = 1;              // unknown
  b["device"]["serial"] = "has space";          // bad identifier
  b["settings"] = json::object();               // not for this kind
  const auto p = validateBodyStructure(b);
  ASSERT_EQ(p.size(), 6u) << ::testing::PrintToString(p);
  auto has = [&](const std::string& s) {
    for (const auto& x : p)
      if (x.find(s) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has("levels[1].peak_torque_Nm: missing"));
  EXPECT_TRUE(has("levels[2].motor_target_counts: expected an integer"));
  EXPECT_TRUE(has("(wearer.height_m) = 3 m is not accepted: expected a value from 1.2 to 2.3 m"));
  EXPECT_TRUE(has("controller.\"surprise\": unknown field"));
  EXPECT_TRUE(has("device.serial = \"has space\" is not accepted"));
  EXPECT_TRUE(has("settings: not used by this device kind"));
  EXPECT_THROW(fromBody(b), exo::InputError);
}

TEST(Schema, FindFieldResolvesDottedPathsThroughArrays) {
  ASSERT_NE(findBodyField("levels.nut_travel_m"), nullptr);
  EXPECT_EQ(findBodyField("levels.nut_travel_m")->param.unit.symbol, "mm");
  EXPECT_EQ(findBodyField("limits.nope"), nullptr);
  EXPECT_TRUE(findBodyField("controller.kp_A_per_rad")->settable);
  EXPECT_FALSE(findBodyField("levels.peak_torque_Nm")->settable);
}
