#include "fixtures.hpp"

#include <unistd.h>

#include <filesystem>

#include "exo/common/asset_dir.hpp"
#include "exo/common/units.hpp"
#include "exo/config/build_config.hpp"
#include "exo/config/motorised_levels.hpp"
#include "exo/testing/scratch_dir.hpp"

namespace exo::config::fixture {

namespace {
torque::Preset preset(const std::string& name) {
  return torque::findPreset(name, assetSearchPath(EXOSTUDIO_ASSET_DIR));
}
}  // namespace

const torque::Preset& motorisedPreset() {
  static const torque::Preset p = preset(kSemiActivePreset);
  return p;
}
BuiltConfig exportSemiActive(const AssistTarget& target, double mass_kg) {
  const Wearer w = makeWearer({1.75, mass_kg});
  ExportInputs in = exportInputsFromPreset(DeviceKind::SemiActive, motorisedPreset());
  in.semi.target = target;
  RailSetting rail;
  rail.task_rad = degToRad(110.0);
  return buildDeviceConfig(in, w, rail, false, "0.1.0");
}

const torque::Preset& pulleyPreset() {
  static const torque::Preset p = preset("pulley_hit_pose");
  return p;
}
const torque::Preset& springCamPreset() {
  static const torque::Preset p = preset("spring_cam");
  return p;
}

DeviceConfig sampleSemiActive(double task_deg, double height_m, double mass_kg) {
  SemiActiveInputs in;
  in.wearer.height_m = height_m;
  in.wearer.mass_kg = mass_kg;
  in.task_angle_rad = degToRad(task_deg);
  in.device.serial = "SASE-0042";
  const torque::ParamValues& p = motorisedPreset().params;
  in.mechanism = mechanismRecordOf(p);
  in.limits = semiActiveLimitsOf(p);
  const Wearer w = makeWearer(in.wearer);
  const DeviceLevelTable t =
      calcMotorisedLevelTable(w, calcBetaForTask(w, degToRad(task_deg), p).beta_rad, p);
  return makeSemiActiveConfig(in, t, "0.1.0");
}

DeviceConfig samplePulley() {
  PassiveInputs in = passiveInputsFromPreset(DeviceKind::PassivePulley, pulleyPreset());
  in.device.serial = "POSE-0007";
  return makePassiveConfig(in, "0.1.0");
}

DeviceConfig sampleSpringCam() {
  PassiveInputs in = passiveInputsFromPreset(DeviceKind::PassiveSpringCam, springCamPreset());
  in.device.serial = "DING-0001";
  return makePassiveConfig(in, "0.1.0");
}

const KeyPair& testKeys() {
  static const KeyPair k = generateKeyPair();
  return k;
}

const KeyPair& otherKeys() {
  static const KeyPair k = generateKeyPair();
  return k;
}

std::string freshDir(const std::string& name) {
  return exo::testing::scratchDir("config_" + name);
}

}  // namespace exo::config::fixture
