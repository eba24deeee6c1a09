// exostudio-device-check FILE --pubkey KEY [--firmware X.Y.Z]
// What the device does with a configuration file before it uses it: verify checksum and
// signature against the installed public key, migrate, check structure and limits, check the
// firmware range, and print the level table. Each kind of refusal has its own message and exit
// code (docs/cli.md):
//   0 ok, 2 usage, 3 unreadable, 4 truncated, 5 malformed, 6 wrong version, 7 checksum
//   mismatch, 8 unsigned, 9 bad signature, 10 invalid content, 11 unsafe, 12 firmware.

#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/config/config_file.hpp"
#include "exo/config/key_files.hpp"
#include "exo/config/version.hpp"

namespace {

constexpr const char* kDeviceFirmware = "1.0.0";  // the firmware this program stands for

int usage(const std::string& why) {
  std::cerr << "error: " << why << "\n"
            << "usage: exostudio-device-check FILE --pubkey KEY [--firmware X.Y.Z]\n"
            << "  FILE      device configuration file (exostudio-cli export)\n"
            << "  --pubkey  the studio's public key installed on the device (device-signing.pub)\n"
            << "  --firmware  firmware version to check the file against (default "
            << kDeviceFirmware << ")\n";
  return 2;
}

void printTable(const exo::config::DeviceConfig& c) {
  using exo::radToDeg;
  std::printf("device: %s %s serial %s, firmware %s to %s\n",
              exo::config::toString(c.device.kind).c_str(), c.device.model.c_str(),
              c.device.serial.c_str(), c.device.firmware_min_version.c_str(),
              c.device.firmware_max_version.c_str());
  std::printf("wearer: %.3f m, %.1f kg, arm load at 90 deg %.3f N m\n", c.wearer.spec.height_m,
              c.wearer.spec.mass_kg, c.wearer.load_torque_90deg_Nm);
  if (c.device.kind != exo::config::DeviceKind::SemiActive) {
    const auto& s = *c.settings;
    std::printf("settings sheet: spring %s, %.2f N/mm, pretension %.2f mm\n", s.spring_part.c_str(),
                s.spring_stiffness_N_per_m / 1000.0, s.pretension_m * 1000.0);
    if (s.pulley_hole)
      std::printf("  pulley hole %lld (alpha %.1f deg)\n", static_cast<long long>(*s.pulley_hole),
                  radToDeg(*s.pulley_hole_angle_rad));
    if (s.beta_slot)
      std::printf("  beta slot %lld (beta %.1f deg)\n", static_cast<long long>(*s.beta_slot),
                  radToDeg(*s.beta_rad));
    if (s.hinge_start_angle_rad)
      std::printf("  hinge start angle %.1f deg\n", radToDeg(*s.hinge_start_angle_rad));
    return;
  }
  std::printf("PATA %.1f deg, beta %.1f deg; flexion limit %.1f deg\n", radToDeg(c.pata->pata_rad),
              radToDeg(c.pata->beta_rad), radToDeg(c.limits.max_flexion_rad));
  std::printf("%-6s %-7s %10s %11s %13s %14s\n", "level", "name", "torque_Nm", "nut_mm",
              "spring_mm", "motor_counts");
  auto row = [](const exo::config::Level& l) {
    std::printf("%-6d %-7s %10.3f %11.3f %13.3f %14lld\n", l.level, l.name.c_str(),
                l.peak_torque_Nm, l.nut_travel_m * 1000.0, l.spring_extension_m * 1000.0,
                static_cast<long long>(l.motor_target_counts));
  };
  row(*c.free_mode);
  for (const auto& l : c.levels) row(l);
}

}  // namespace

int main(int argc, char** argv) {
  std::string file, pubkey_path, firmware = kDeviceFirmware;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--pubkey" || a == "--firmware") && i + 1 < argc) {
      (a == "--pubkey" ? pubkey_path : firmware) = argv[++i];
    } else if (a == "--help" || a == "-h") {
      usage("help requested");
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option " + a);
    } else if (file.empty()) {
      file = a;
    } else {
      return usage("more than one FILE");
    }
  }
  if (file.empty()) return usage("no FILE given");
  if (pubkey_path.empty())
    return usage("no --pubkey given: the device needs the studio's public key");
  exo::config::PublicKey key;
  try {
    key = exo::config::loadPublicKey(pubkey_path);
  } catch (const std::exception& e) {
    return usage(std::string("public key: ") + e.what());
  }
  exo::config::ReadOptions opt;
  opt.public_key = &key;
  try {  // strict major.minor.patch: a malformed version is a usage error (D-BAD-DEV-1)
    opt.firmware_version = exo::config::parseVersionOrThrow(firmware, "--firmware");
  } catch (const exo::InputError& e) {
    return usage(e.what());
  }
  const exo::config::ReadResult r = exo::config::readConfigFile(file, opt);
  if (!r.ok()) {
    std::cerr << "REFUSED (" << exo::config::toString(r.status) << ", exit "
              << static_cast<int>(r.status) << ")\n";
    for (const auto& m : r.messages) std::cerr << "  " << m << '\n';
    return static_cast<int>(r.status);
  }
  std::printf("OK: signature by key %s verified, sha256 %s, format version %d%s\n",
              r.key_id.c_str(), r.sha256.c_str(), r.file_version,
              r.migration_steps.empty() ? "" : " (migrated)");
  printTable(*r.config);
  return 0;
}
