#include "fixtures.hpp"

#include <unistd.h>

#include <filesystem>

#include "exo/config/build_config.hpp"

namespace exo::config::fixture {

DeviceConfig sampleSemiActive(double task_deg, double height_m, double mass_kg) {
  SemiActiveInputs in;
  in.wearer.height_m = height_m;
  in.wearer.mass_kg = mass_kg;
  in.task_angle_rad = degToRad(task_deg);
  in.device.serial = "SASE-0042";
  const Spec43Params p;
  const LevelTable t = calcLevelTableSpec43(p, makeWearer(in.wearer), calcBetaForPataSpec43(p, degToRad(task_deg)));
  return makeSemiActiveConfig(in, t, "0.1.0");
}

DeviceConfig samplePulley() {
  PassiveInputs in = defaultPassiveInputs(DeviceKind::PassivePulley);
  in.device.serial = "POSE-0007";
  return makePassiveConfig(in, "0.1.0");
}

DeviceConfig sampleSpringCam() {
  PassiveInputs in = defaultPassiveInputs(DeviceKind::PassiveSpringCam);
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
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("exo_config_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

}  // namespace exo::config::fixture
