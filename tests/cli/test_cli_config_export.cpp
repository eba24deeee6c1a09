// exostudio-cli export: a signed file that verifies, every reason for an unsafe configuration,
// and clear bad-input errors (exit 2).

#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.hpp"
#include "exo/common/atomic_file.hpp"

namespace {
std::string keyDir(const std::string& base) {
  const std::string d = base + "/keys";
  const CliResult r = runCli({"keygen", "--dir", d});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return d;
}
}  // namespace

TEST(CliExport, WritesASignedFileWhoseLevelsFollowSpec43) {
  const std::string base = makeTempDir("export_ok");
  const std::string keys = keyDir(base);
  const std::string out = base + "/device.json";
  const CliResult r = runCli({"export", "--height", "1.75", "--weight", "85", "--task-deg", "120", "--serial",
                              "SASE-7", "--key-dir", keys, "-o", out, "--json", "--csv", base + "/levels.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["command"], "export");
  EXPECT_EQ(j["inputs"]["task_deg"], 120.0);
  EXPECT_EQ(j["format_version"], 2);
  const auto& levels = j["body"]["levels"];
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_NEAR(levels[0]["peak_torque_Nm"].get<double>(), 6.30, 0.02 * 6.30);  // SPEC table III row 1
  EXPECT_EQ(levels[1]["motor_target_counts"].get<long long>() - levels[0]["motor_target_counts"].get<long long>(),
            6LL * 333 * 1024);
  EXPECT_EQ(j["body"]["device"]["serial"], "SASE-7");
  EXPECT_EQ(j["sha256"].get<std::string>().size(), 64u);
  const std::string csv = exo::readFile(base + "/levels.csv");
  EXPECT_EQ(csv.rfind("level,peak_torque_Nm,nut_travel_m,spring_extension_m,spindle_angle_rad,motor_target_counts\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  const CliResult v = runCli({"verify", out, "--pubkey", keys + "/device-signing.pub"});
  EXPECT_EQ(v.exit_code, 0) << v.err;
  std::filesystem::remove_all(base);
}

TEST(CliExport, AnUnsafeConfigurationIsRefusedWithEveryReasonAndNothingIsWritten) {
  const std::string base = makeTempDir("export_unsafe");
  const std::string keys = keyDir(base);
  const std::string out = base + "/device.json";
  const CliResult r = runCli({"export", "--height", "1.75", "--weight", "85", "--beta-deg", "0", "--key-dir", keys,
                              "-o", out, "--set", "limits.max_assist_torque_Nm=7", "--set",
                              "limits.max_spring_extension_m=0.03"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("(4 reasons)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("levels[1].peak_torque_Nm = 7.6936 N m exceeds limits.max_assist_torque_Nm = 7 N m"), std::string::npos);
  EXPECT_NE(r.err.find("levels[2].peak_torque_Nm = 9.1336 N m exceeds"), std::string::npos);
  EXPECT_NE(r.err.find("levels[1].spring_extension_m = 32.057 mm exceeds limits.max_spring_extension_m = 30 mm"), std::string::npos);
  EXPECT_NE(r.err.find("levels[2].spring_extension_m = 38.057 mm exceeds"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_TRUE(r.out.empty());
  std::filesystem::remove_all(base);
}

TEST(CliExport, PassiveDevicesExportTheirSettingsSheet) {
  const std::string base = makeTempDir("export_passive");
  const std::string keys = keyDir(base);
  const CliResult p = runCli({"export", "--device", "pulley", "--height", "1.7", "--weight", "70", "--beta-deg", "10",
                              "--set", "settings.beta_slot=8", "--set", "settings.pretension_m=0.025", "--key-dir",
                              keys, "-o", base + "/pulley.json", "--json"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const auto pj = p.json();
  const auto& s = pj["body"]["settings"];
  EXPECT_EQ(s["beta_slot"], 8);
  EXPECT_NEAR(s["beta_rad"].get<double>(), 10.0 * 3.141592653589793 / 180.0, 1e-8);  // 9 digits stored
  EXPECT_EQ(s["pretension_m"], 0.025);
  EXPECT_EQ(pj["body"]["device"]["kind"], "passive_pulley");
  EXPECT_FALSE(pj["body"].contains("levels"));
  const CliResult c = runCli({"export", "--device", "spring-cam", "--height", "1.7", "--weight", "70", "--set",
                              "settings.hinge_start_angle_rad=2.5", "--key-dir", keys, "-o", base + "/cam.json", "--json"});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto cj = c.json();
  EXPECT_EQ(cj["body"]["settings"]["hinge_start_angle_rad"], 2.5);
  EXPECT_FALSE(cj["body"]["settings"].contains("pulley_hole"));
  std::filesystem::remove_all(base);
}

TEST(CliExport, BadInputExitsWithTwoAndNamesTheProblem) {
  const std::string base = makeTempDir("export_bad");
  const std::string keys = keyDir(base);
  const std::string out = base + "/x.json";
  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"--task-deg", "170"}, "the PATA can be set from 90 to 150 deg"},
      {{"--beta-deg", "40"}, "Rail angle (beta_deg) = 40 deg is not accepted"},
      {{}, "needs --task-deg"},
      {{"--task-deg", "120", "--beta-deg", "0"}, "excludes"},
      {{"--task-deg", "120", "--set", "levels.peak_torque_Nm=3"}, "not KEY=VALUE with a key this device accepts"},
      {{"--task-deg", "120", "--set", "controller.kp_A_per_rad=abc"}, "is not a finite number"},
      {{"--task-deg", "120", "--set", "controller.kp_A_per_rad=500"}, "Proportional gain (controller.kp_A_per_rad) = 500"},
      {{"--task-deg", "120", "--device", "hover"}, "--device 'hover' is not known"},
      {{"--task-deg", "120", "--serial", "bad serial"}, "device.serial"},
      {{"--task-deg", "120", "--key-dir", base + "/nokeys"}, "exostudio-cli keygen"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args{"export", "--height", "1.75", "--weight", "80", "-o", out};
    args.insert(args.end(), c.args.begin(), c.args.end());
    if (std::find(c.args.begin(), c.args.end(), "--key-dir") == c.args.end()) {
      args.push_back("--key-dir");
      args.push_back(keys);
    }
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << c.message << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.message;
  }
  std::filesystem::remove_all(base);
}
