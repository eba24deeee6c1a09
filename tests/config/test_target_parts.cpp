// The device's parts on the arm in level 1's target (issue 12, docs/decisions.md D-PART-8): the
// export sets the levels from 50 % of the load at 90 deg with the parts, records the parts in
// the wearer record, and the validator and the device check the levels against the parts the
// file names; a file without the key is the arm alone, as before.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/config/codec.hpp"
#include "exo/config/config_file.hpp"
#include "exo/config/schema.hpp"
#include "exo/config/validate.hpp"
#include "exo/project/device_export.hpp"
#include "exo/project/device_project.hpp"
#include "exo/project/project_file.hpp"
#include "fixtures.hpp"

namespace exo::config {
namespace {

// Seed 000's arm link (0.08 kg at 0.13 m on the upper arm) and a 0.1 kg forearm cuff at 0.1 m
// below the elbow.
std::vector<DevicePart> seedParts() {
  return {DevicePart("arm link", 0.08, 0.13),
          DevicePart("forearm cuff", 0.1, 0.1, ArmSegment::kForearm)};
}

TEST(TargetParts, LevelOneCarriesHalfTheLoadOfThePartsAt90Deg) {
  const Wearer w = makeWearer({1.75, 70.0});
  const BuiltConfig arm = fixture::exportSemiActive({});
  const BuiltConfig parts = fixture::exportSemiActive({false, 0.0, seedParts()});
  // By hand: at 90 deg with a straight arm an upper-arm part weighs g m d, a forearm part
  // g m (L_upper + d).
  const double upper = w.segments[0].length_m;
  const double added = 0.5 * kGravity * (0.08 * 0.13 + 0.1 * (upper + 0.1));
  const double expected = calcAssistTarget(w) + added;
  EXPECT_NEAR(calcAssistTarget(w, {false, 0.0, seedParts()}), expected, 1e-12);
  // Level 1's peak is tau_low (solved to 1e-9; stored to 9 digits): 1e-6 relative, the
  // validator's tolerance.
  EXPECT_NEAR(parts.config.levels[0].peak_torque_Nm, expected, 1e-6 * expected);
  EXPECT_GT(parts.config.levels[0].peak_torque_Nm - arm.config.levels[0].peak_torque_Nm, 0.25);
  // The record: both parts, as point masses at their centres of mass.
  const std::vector<PartRecord>& rec = parts.config.wearer.target_device_parts;
  ASSERT_EQ(rec.size(), 2u);
  EXPECT_EQ(rec[0], (PartRecord{ArmSegment::kUpperArm, 0.08, 0.13}));
  EXPECT_EQ(rec[1], (PartRecord{ArmSegment::kForearm, 0.1, 0.1}));
  EXPECT_TRUE(arm.config.wearer.target_device_parts.empty());
  EXPECT_FALSE(toBody(arm.config)["wearer"].contains("target_device_parts"));
  const auto reasons = validateConfig(parts.config);
  EXPECT_TRUE(reasons.empty()) << reasons.front();
  EXPECT_TRUE(validateBodyStructure(toBody(parts.config)).empty());
}

TEST(TargetParts, TheFileRoundTripsAndTheDeviceChecksThePartsItNames) {
  const DeviceConfig parts = fixture::exportSemiActive({false, 0.0, seedParts()}).config;
  const std::string path = fixture::freshDir("target_parts") + "/device.json";
  const ReadResult r = exportAndVerify(path, parts, fixture::testKeys().secret_key);
  ASSERT_TRUE(r.ok()) << (r.messages.empty() ? "" : r.messages.front());
  EXPECT_EQ(*r.config, parts);
  // The same levels without the parts: level 1 is no longer this wearer's low level.
  DeviceConfig dropped = parts;
  dropped.wearer.target_device_parts.clear();
  bool named = false;
  for (const std::string& s : validateConfig(dropped))
    named |= s.find("is not the low level") != std::string::npos;
  EXPECT_TRUE(named);
  // A part moved in the file (signed again) no longer gives its levels either.
  DeviceConfig moved = parts;
  moved.wearer.target_device_parts[0].com_m = 0.25;
  EXPECT_FALSE(validateConfig(moved).empty());
}

TEST(TargetParts, AMeshPartIsRecordedAtItsCentreOfMass) {
  // A part whose mesh puts its COM 0.02 m further along than its offset: the record holds the
  // COM, which is what the load at 90 deg sees (resolvePart).
  DevicePart cuff("cuff", 0.2, 0.1);
  PartMesh mesh;
  mesh.volume_m3 = 1e-4;
  mesh.com_m = {0.02, 0.0, 0.0};
  cuff.mesh = mesh;
  const std::vector<PartRecord> rec = partRecordsOf({cuff});
  ASSERT_EQ(rec.size(), 1u);
  EXPECT_NEAR(rec[0].com_m, 0.12, 1e-15);
  const Wearer w = makeWearer({1.75, 70.0});
  EXPECT_NEAR(calcAssistTarget(w, {false, 0.0, {cuff}}),
              calcAssistTarget(w, {false, 0.0, devicePartsOf(rec)}), 1e-12);
}

TEST(TargetParts, TheSchemaBoundsThePartsAndNamesTheField) {
  const DeviceConfig parts = fixture::exportSemiActive({false, 0.0, seedParts()}).config;
  nlohmann::json body = toBody(parts);
  body["wearer"]["target_device_parts"][1]["segment"] = "hand";
  body["wearer"]["target_device_parts"][0]["mass_kg"] = 9.0;
  const auto problems = validateBodyStructure(body);
  ASSERT_EQ(problems.size(), 2u) << ::testing::PrintToString(problems);
  EXPECT_NE(problems[0].find("wearer.target_device_parts[0].mass_kg"), std::string::npos)
      << problems[0];
  EXPECT_NE(problems[1].find("wearer.target_device_parts[1].segment"), std::string::npos)
      << problems[1];
  // The passive devices have no level 1: the key is refused there.
  DeviceConfig pulley = fixture::samplePulley();
  nlohmann::json pb = toBody(pulley);
  pb["wearer"]["target_device_parts"] = body["wearer"]["target_device_parts"];
  EXPECT_FALSE(validateBodyStructure(pb).empty());
}

TEST(TargetParts, TheProjectsPartsAreTheTargetsAndAnImportKeepsThem) {
  Project p;
  p.task.device_masses = seedParts();
  EXPECT_EQ(assistTargetOf(p).device_parts, seedParts());
  const DeviceConfig parts = fixture::exportSemiActive({false, 0.0, seedParts()}).config;
  // Into the same project: its own parts (names and all) stay.
  EXPECT_EQ(projectFromDevice(parts, p).task.device_masses, seedParts());
  // Into an empty project: the file's parts as point masses, the same target.
  const Project fresh = projectFromDevice(parts, Project{});
  ASSERT_EQ(fresh.task.device_masses.size(), 2u);
  EXPECT_EQ(fresh.task.device_masses[1].segment, ArmSegment::kForearm);
  const Wearer w = makeWearer(parts.wearer.spec);
  EXPECT_NEAR(calcAssistTarget(w, assistTargetOf(fresh)), parts.levels[0].peak_torque_Nm,
              1e-6 * parts.levels[0].peak_torque_Nm);
}

}  // namespace
}  // namespace exo::config
