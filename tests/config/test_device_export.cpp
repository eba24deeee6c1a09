// The export path shared by the CLI and the studio (exo/project/device_export.hpp).

#include <gtest/gtest.h>

#include <filesystem>

#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/config/motorised_levels.hpp"
#include "exo/config/validate.hpp"
#include "exo/project/device_export.hpp"
#include "exo/torque/motorised.hpp"
#include "fixtures.hpp"

namespace exo::config {
namespace {
using namespace exo::project;

namespace fs = std::filesystem;

TEST(DeviceExport, MechanismIdsMapToTheirDeviceKinds) {
  EXPECT_EQ(deviceKindForMechanism("motorised"), DeviceKind::SemiActive);
  EXPECT_EQ(deviceKindForMechanism("pulley"), DeviceKind::PassivePulley);
  EXPECT_EQ(deviceKindForMechanism("spring_cam"), DeviceKind::PassiveSpringCam);
  EXPECT_FALSE(deviceKindForMechanism("spring_cam_paper"));
  EXPECT_EQ(defaultPresetName(DeviceKind::SemiActive), "motorised_hit_sase");
  EXPECT_EQ(defaultPresetName(DeviceKind::PassivePulley), "pulley_hit_pose");
}

TEST(DeviceExport, APresetOfAnotherMechanismIsRefused) {
  try {
    (void)exportInputsFromPreset(DeviceKind::SemiActive, fixture::pulleyPreset());
    FAIL() << "accepted a pulley preset for the semi-active device";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not fit the semi-active device"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(
      (void)exportInputsFromPreset(DeviceKind::PassiveSpringCam, fixture::motorisedPreset()),
      InputError);
}

TEST(DeviceExport, TheSemiActiveFileIsTheModelsLevelTableAtTheTaskAngle) {
  const Wearer w = makeWearer({1.75, 85.0});
  const ExportInputs in =
      exportInputsFromPreset(DeviceKind::SemiActive, fixture::motorisedPreset());
  RailSetting rail;
  rail.task_rad = degToRad(120.0);
  const BuiltConfig b = buildDeviceConfig(in, w, rail, false, "0.1.0");
  // Same inputs as the fixture (which builds it by hand from the same functions), except serial
  // and the controller: the export's is the preview's default loop (controllerGainsOf).
  DeviceConfig expected = fixture::sampleSemiActive(120.0, 1.75, 85.0);
  expected.device.serial = b.config.device.serial;
  ASSERT_TRUE(b.config.controller);
  const ControllerGains g = controllerGainsOf(control::ControllerSettings{});
  for (const ControllerGainKey& k : controllerGainKeys())  // reals stored with 9 significant digits
    EXPECT_NEAR((*b.config.controller).*k.member, g.*k.member, 1e-8 * std::abs(g.*k.member))
        << k.file_key;
  expected.controller = b.config.controller;
  EXPECT_EQ(b.config, expected);
  ASSERT_TRUE(b.levels);
  EXPECT_EQ(b.levels->model, "motorised");
  EXPECT_TRUE(validateConfig(b.config).empty());
}

TEST(DeviceExport, TheRailSettingIsRequiredOnceForTheSemiActiveDevice) {
  const Wearer w = makeWearer({1.75, 70.0});
  const ExportInputs in =
      exportInputsFromPreset(DeviceKind::SemiActive, fixture::motorisedPreset());
  EXPECT_THROW((void)buildDeviceConfig(in, w, {}, false, "0.1.0"), InputError);
  // Both: beta sets the rod, the task angle is recorded (the studio's case).
  RailSetting both;
  both.task_rad = 2.0;
  both.beta_rad = 0.05;
  const BuiltConfig with_both = buildDeviceConfig(in, w, both, false, "0.1.0");
  EXPECT_NEAR(with_both.config.pata->beta_rad, 0.05, 1e-9);
  ASSERT_TRUE(with_both.config.pata->task_angle_rad);
  EXPECT_NEAR(*with_both.config.pata->task_angle_rad, 2.0, 1e-9);
  RailSetting off;
  off.beta_rad = degToRad(31.0);
  try {
    (void)buildDeviceConfig(in, w, off, false, "0.1.0");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("beta_deg"), std::string::npos) << e.what();
  }
  RailSetting beta;
  beta.beta_rad = degToRad(10.0);
  const BuiltConfig b = buildDeviceConfig(in, w, beta, false, "0.1.0");
  EXPECT_NEAR(b.config.pata->beta_rad, degToRad(10.0), 1e-9);
  EXPECT_FALSE(b.config.pata->task_angle_rad);
}

TEST(DeviceExport, PassiveSheetsTakeOnlyTheirOwnSettings) {
  const Wearer w = makeWearer({1.75, 70.0});
  const ExportInputs cam =
      exportInputsFromPreset(DeviceKind::PassiveSpringCam, fixture::springCamPreset());
  RailSetting beta;
  beta.beta_rad = 0.0;
  EXPECT_THROW((void)buildDeviceConfig(cam, w, beta, false, "0.1.0"), InputError);
  const ExportInputs pulley =
      exportInputsFromPreset(DeviceKind::PassivePulley, fixture::pulleyPreset());
  beta.beta_rad = degToRad(10.0);
  const BuiltConfig b = buildDeviceConfig(pulley, w, beta, false, "0.1.0");
  EXPECT_EQ(*b.config.settings->beta_slot, 8);  // slots every 5 deg from slot 0 = -30 deg
  EXPECT_FALSE(b.levels);
}

TEST(DeviceExport, AnUnsafeConfigurationIsNotWritten) {
  DeviceConfig c = fixture::sampleSemiActive();
  c.limits.max_assist_torque_Nm = 7.0;  // medium and high exceed it
  const std::string path = fixture::freshDir("export_unsafe") + "/device.json";
  try {
    (void)exportAndVerify(path, c, fixture::testKeys().secret_key);
    FAIL() << "wrote an unsafe configuration";
  } catch (const UnsafeConfigError& e) {
    EXPECT_EQ(e.reasons(), validateConfig(c));
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(DeviceExport, AWrittenFileReadsBackSignedWithTheSameChecksum) {
  const DeviceConfig c = fixture::sampleSemiActive();
  const std::string path = fixture::freshDir("export_ok") + "/device.json";
  const ReadResult r = exportAndVerify(path, c, fixture::testKeys().secret_key);
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.signature_checked);
  EXPECT_EQ(r.key_id, keyId(fixture::testKeys().public_key));
  const std::string text = readFile(path);
  EXPECT_EQ(text, encodeConfigFile(c, &fixture::testKeys().secret_key));
  EXPECT_EQ(*r.config, c);
}

TEST(DeviceExport, TheKeyPairIsCreatedOncePrivateThenReused) {
  const KeyPaths paths = keyPathsIn(fixture::freshDir("export_keys") + "/keys");
  const StudioKey first = loadOrCreateKeyPair(paths);
  EXPECT_TRUE(first.created);
  EXPECT_EQ(fs::status(paths.secret_path).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(loadPublicKey(paths.public_path), first.public_key);
  const StudioKey second = loadOrCreateKeyPair(paths);
  EXPECT_FALSE(second.created);
  EXPECT_EQ(second.public_key, first.public_key);
  // Half a pair is not silently replaced (the device holds the old public key).
  fs::remove(paths.public_path);
  EXPECT_THROW((void)loadOrCreateKeyPair(paths), InputError);
  EXPECT_TRUE(fs::exists(paths.secret_path));
}

}  // namespace
}  // namespace exo::config
