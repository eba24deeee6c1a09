// Validation against physical and safety limits lists every reason (D-CONFIG-5).

#include <gtest/gtest.h>

#include "exo/config/validate.hpp"
#include "fixtures.hpp"

using namespace exo::config;

namespace {
bool contains(const std::vector<std::string>& v, const std::string& s) {
  for (const auto& x : v)
    if (x.find(s) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(Validate, TheSampleConfigurationsPass) {
  EXPECT_TRUE(validateConfig(fixture::sampleSemiActive()).empty()) << ::testing::PrintToString(validateConfig(fixture::sampleSemiActive()));
  EXPECT_TRUE(validateConfig(fixture::samplePulley()).empty());
  EXPECT_TRUE(validateConfig(fixture::sampleSpringCam()).empty());
}

TEST(Validate, AnUnsafeConfigurationGetsEveryReasonNotJustTheFirst) {
  DeviceConfig c = fixture::sampleSemiActive();
  c.limits.max_assist_torque_Nm = 7.0;     // medium (7.69) and high (9.13 N m) exceed it
  c.limits.max_load_fraction = 0.6;        // 0.5 low ok; medium 0.615, high 0.73 of 12.5 N m exceed
  c.limits.max_spring_extension_m = 0.035; // high level stretches 38.1 mm
  c.limits.nut_travel_max_m = -0.005;      // high level at -1.3 mm is beyond
  c.pata->pata_rad = exo::degToRad(175.0);  // beyond the flexion limit (170 deg)
  const auto r = validateConfig(c);
  EXPECT_EQ(r.size(), 7u) << ::testing::PrintToString(r);
  EXPECT_TRUE(contains(r, "levels[1].peak_torque_Nm = 7.6936 N m exceeds limits.max_assist_torque_Nm = 7 N m"));
  EXPECT_TRUE(contains(r, "levels[2].peak_torque_Nm = 9.1336 N m exceeds limits.max_assist_torque_Nm"));
  EXPECT_TRUE(contains(r, "levels[1].peak_torque_Nm = 7.6936 N m is 61.51 % of the wearer's arm load"));
  EXPECT_TRUE(contains(r, "levels[2].peak_torque_Nm = 9.1336 N m is 73.03 %"));
  EXPECT_TRUE(contains(r, "levels[2].spring_extension_m = 38.057 mm exceeds limits.max_spring_extension_m = 35 mm"));
  EXPECT_TRUE(contains(r, "levels[2].nut_travel_m = -1.2939 mm is outside the screw's range"));
  EXPECT_TRUE(contains(r, "pata.pata_rad = 175 deg exceeds limits.max_flexion_rad = 170 deg"));
  EXPECT_TRUE(contains(r, "pata.task_angle_rad") == false);  // 120 deg is fine
  EXPECT_FALSE(contains(r, "levels[1].nut_travel_m"));  // medium at -7.3 mm is within -50..-5 mm
  const UnsafeConfigError e(r);
  EXPECT_EQ(e.reasons().size(), r.size());
  EXPECT_NE(std::string(e.what()).find("(7 reasons)"), std::string::npos);
}

TEST(Validate, ASmallWearerIsRefusedForOverAssistAtTheHighLevel) {
  // 1.40 m, 35 kg: tau_load(90) ~ 4.1 N m; the high level adds 2 x 1.44 N m to 2.05 N m, i.e.
  // about 120 % of the arm load: the device would push the arm up.
  const DeviceConfig c = fixture::sampleSemiActive(120.0, 1.40, 35.0);
  const auto r = validateConfig(c);
  ASSERT_EQ(r.size(), 1u) << ::testing::PrintToString(r);
  EXPECT_TRUE(contains(r, "levels[2].peak_torque_Nm"));
  EXPECT_TRUE(contains(r, "above limits.max_load_fraction = 100 %"));
}

TEST(Validate, InconsistentDriveNumbersAndSlackLevelsAreCaught) {
  DeviceConfig c = fixture::sampleSemiActive();
  c.levels[0].motor_target_counts += 5;           // no longer the nut travel in counts
  c.levels[1].nut_travel_m += 0.001;              // 7 mm above low, 5 mm below high
  c.free_mode->spring_extension_m = 0.001;        // stretched in free mode
  c.levels[2].spring_extension_m = -0.001;        // slack at an assistance level
  c.wearer.load_torque_90deg_Nm *= 1.1;           // not this wearer
  c.device.firmware_min_version = "2.0.0";        // newer than max 1.999.999
  const auto r = validateConfig(c);
  EXPECT_TRUE(contains(r, "levels[0].motor_target_counts = -4533125 does not match"));
  EXPECT_TRUE(contains(r, "levels[1].nut_travel_m is 7 mm above the level below"));
  EXPECT_TRUE(contains(r, "levels[2].nut_travel_m is 5 mm above the level below"));
  EXPECT_TRUE(contains(r, "levels[1].spindle_angle_rad"));
  EXPECT_TRUE(contains(r, "free_mode.spring_extension_m = 1 mm"));
  EXPECT_TRUE(contains(r, "levels[2].spring_extension_m = -1 mm: the wire is slack"));
  EXPECT_TRUE(contains(r, "does not match the wearer model"));
  EXPECT_TRUE(contains(r, "firmware_min_version 2.0.0 is newer"));
}

TEST(Validate, PassiveHingeStartBeyondTheFlexionLimitIsRefused) {
  DeviceConfig c = fixture::sampleSpringCam();
  c.settings->hinge_start_angle_rad = exo::degToRad(175.0);
  const auto r = validateConfig(c);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(contains(r, "settings.hinge_start_angle_rad = 175 deg exceeds limits.max_flexion_rad = 170 deg"));
}

TEST(Validate, VersionsCompareNumerically) {
  EXPECT_LT(compareVersions("1.9.0", "1.10.0"), 0);
  EXPECT_EQ(compareVersions("2.0.0", "2.0.0"), 0);
  EXPECT_GT(compareVersions("2.0.1", "2.0.0"), 0);
}
