// exostudio-cli export: a signed file that verifies, every reason for an unsafe configuration,
// and clear bad-input errors (exit 2).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cli_runner.hpp"
#include "exo/common/atomic_file.hpp"
#include "exo/testing/box_stl.hpp"

namespace {
std::string keyDir(const std::string& base) {
  const std::string d = base + "/keys";
  const CliResult r = runCli({"keygen", "--dir", d});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return d;
}
}  // namespace

TEST(CliExport, WritesASignedFileWhoseLevelsAreTheMotorisedModels) {
  const std::string base = makeTempDir("export_ok");
  const std::string keys = keyDir(base);
  const std::string out = base + "/device.json";
  const CliResult r =
      runCli({"export", "--height", "1.75", "--weight", "85", "--task-deg", "120", "--serial",
              "SASE-7", "--key-dir", keys, "-o", out, "--json", "--csv", base + "/levels.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["command"], "export");
  EXPECT_EQ(j["inputs"]["task_deg"], 120.0);
  EXPECT_EQ(j["inputs"]["preset"], "motorised_hit_sase");
  EXPECT_EQ(j["format_version"], 2);
  EXPECT_EQ(j["levels_model"], "motorised");
  const auto& body = j["body"];
  EXPECT_EQ(body["levels_model"], "motorised");
  // The model's PATA: beta solved on the motorised mechanism, within 0.01 deg of the task
  // (1e-4 deg bisection; the file stores 9 digits).
  EXPECT_NEAR(body["pata"]["pata_rad"].get<double>() * 180.0 / 3.141592653589793, 120.0, 0.01);
  const auto& levels = body["levels"];
  ASSERT_EQ(levels.size(), 3u);
  // Level 1 = tau_d = 0.5 tau_load(90 deg) of the wearer within 0.1 % (D-TORQUE-B-5), and SPEC
  // table III row 1 (6.30 N m) within 2 %.
  const double tau_d = 0.5 * body["wearer"]["load_torque_90deg_Nm"].get<double>();
  EXPECT_NEAR(levels[0]["peak_torque_Nm"].get<double>(), tau_d, 1e-3 * tau_d);
  EXPECT_NEAR(levels[0]["peak_torque_Nm"].get<double>(), 6.30, 0.02 * 6.30);
  // Drive numbers of the torque model: 4096 quadrature counts per motor turn (D-CONFIG-12).
  EXPECT_EQ(body["mechanism"]["encoder_counts_per_turn"], 4096);
  EXPECT_EQ(body["mechanism"]["gear_ratio"], 333);
  EXPECT_EQ(body["mechanism"]["screw_pitch_m"], 0.001);
  EXPECT_EQ(body["mechanism"]["spring_stiffness_N_per_m"], 12000);
  for (std::size_t k = 0; k < 3; ++k) {
    // counts = nut travel / pitch x 333 x 4096; the nut travel is stored with 9 digits
    // (0.01 count), so +-1.
    const double nut = levels[k]["nut_travel_m"].get<double>();
    EXPECT_LE(std::llabs(levels[k]["motor_target_counts"].get<long long>() -
                         std::llround(nut / 0.001 * 333 * 4096)),
              1);
    if (k > 0) {
      EXPECT_NEAR(nut - levels[k - 1]["nut_travel_m"].get<double>(), 0.006, 1e-8);
      EXPECT_LE(
          std::llabs(levels[k]["motor_target_counts"].get<long long>() -
                     levels[k - 1]["motor_target_counts"].get<long long>() - 6LL * 333 * 4096),
          1);
    }
  }
  EXPECT_EQ(j["body"]["device"]["serial"], "SASE-7");
  EXPECT_EQ(j["sha256"].get<std::string>().size(), 64u);
  const std::string csv = exo::readFile(base + "/levels.csv");
  EXPECT_EQ(csv.rfind("level,peak_torque_Nm,nut_travel_m,spring_extension_m,spindle_angle_rad,"
                      "motor_target_counts\n",
                      0),
            0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  const CliResult v = runCli({"verify", out, "--pubkey", keys + "/device-signing.pub"});
  EXPECT_EQ(v.exit_code, 0) << v.err;
  std::filesystem::remove_all(base);
}

TEST(CliExport, PartsJoinLevelOne) {
  // Seed 000's arm link, 0.08 kg at 0.13 m on the upper arm (a typed mass on a box mesh whose COM
  // is 30 mm beyond its origin at 0.1 m): level 1 carries half its 0.102 N m at 90 deg, the file
  // records it, and the file verifies (D-PART-8).
  const std::string base = makeTempDir("export_parts");
  const std::string keys = keyDir(base);
  const std::string box = exo::testing::writeBoxStl(base + "/link.stl", 0, 60, -20, 20, -10, 10);
  const std::vector<std::string> common{"export", "--height",   "1.75", "--weight",
                                        "70",     "--task-deg", "110",  "--key-dir",
                                        keys,     "--json"};
  auto bare_args = common;
  bare_args.insert(bare_args.end(), {"-o", base + "/bare.json"});
  auto part_args = common;
  part_args.insert(part_args.end(),
                   {"-o", base + "/parts.json", "--part", box + ":upper_arm:0.1:0.08"});
  const CliResult bare = runCli(bare_args), parts = runCli(part_args);
  ASSERT_EQ(bare.exit_code, 0) << bare.err;
  ASSERT_EQ(parts.exit_code, 0) << parts.err;
  const auto a = bare.json()["body"];
  const auto b = parts.json()["body"];
  // Level 1 is solved to tau_low within 1e-6 relative (the validator's tolerance) each time.
  const double added = b["levels"][0]["peak_torque_Nm"].get<double>() -
                       a["levels"][0]["peak_torque_Nm"].get<double>();
  EXPECT_NEAR(added, 0.5 * 9.81 * 0.08 * 0.13, 2e-5);
  ASSERT_EQ(b["wearer"]["target_device_parts"].size(), 1u);
  EXPECT_EQ(b["wearer"]["target_device_parts"][0]["segment"], "upper_arm");
  EXPECT_NEAR(b["wearer"]["target_device_parts"][0]["com_m"].get<double>(), 0.13, 1e-9);
  EXPECT_FALSE(a["wearer"].contains("target_device_parts"));
  const CliResult v =
      runCli({"verify", base + "/parts.json", "--pubkey", keys + "/device-signing.pub"});
  EXPECT_EQ(v.exit_code, 0) << v.err << v.out;
  // A passive device has no level 1 to carry them.
  const CliResult passive =
      runCli({"export", "--device", "pulley", "--height", "1.75", "--weight", "70", "--key-dir",
              keys, "-o", base + "/p.json", "--part", box + ":upper_arm:0.1:0.08"});
  EXPECT_EQ(passive.exit_code, 2);
  EXPECT_NE(passive.err.find("--part"), std::string::npos) << passive.err;
  EXPECT_FALSE(std::filesystem::exists(base + "/p.json"));
  std::filesystem::remove_all(base);
}

TEST(CliExport, AnUnsafeConfigurationIsRefusedWithEveryReasonAndNothingIsWritten) {
  const std::string base = makeTempDir("export_unsafe");
  const std::string keys = keyDir(base);
  const std::string out = base + "/device.json";
  const CliResult r =
      runCli({"export", "--height", "1.75", "--weight", "85", "--beta-deg", "0", "--key-dir", keys,
              "-o", out, "--set", "limits.max_assist_torque_Nm=7", "--set",
              "limits.max_spring_extension_m=0.03"});
  EXPECT_EQ(r.exit_code, 2);
  // Motorised model at beta 0 for 1.75 m, 85 kg: medium 7.16, high 8.07 N m; the spring
  // stretches 41.5 / 47.5 / 53.5 mm.
  EXPECT_NE(r.err.find("(5 reasons)"), std::string::npos) << r.err;
  EXPECT_NE(
      r.err.find(
          "levels[1].peak_torque_Nm = 7.1612 N m exceeds limits.max_assist_torque_Nm = 7 N m"),
      std::string::npos);
  EXPECT_NE(r.err.find("levels[2].peak_torque_Nm = 8.0749 N m exceeds"), std::string::npos);
  EXPECT_NE(
      r.err.find(
          "levels[0].spring_extension_m = 41.511 mm exceeds limits.max_spring_extension_m = 30 mm"),
      std::string::npos);
  EXPECT_NE(r.err.find("levels[1].spring_extension_m = 47.511 mm exceeds"), std::string::npos);
  EXPECT_NE(r.err.find("levels[2].spring_extension_m = 53.511 mm exceeds"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_TRUE(r.out.empty());
  std::filesystem::remove_all(base);
}

TEST(CliExport, PassiveDevicesExportTheirSettingsSheet) {
  const std::string base = makeTempDir("export_passive");
  const std::string keys = keyDir(base);
  const CliResult p = runCli({"export", "--device", "pulley", "--height", "1.7", "--weight", "70",
                              "--beta-deg", "10", "--set", "settings.pretension_m=0.025",
                              "--key-dir", keys, "-o", base + "/pulley.json", "--json"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const auto pj = p.json();
  const auto& s = pj["body"]["settings"];
  EXPECT_EQ(s["beta_slot"], 8);
  EXPECT_NEAR(s["beta_rad"].get<double>(), 10.0 * 3.141592653589793 / 180.0,
              1e-8);  // 9 digits stored
  EXPECT_EQ(s["pretension_m"], 0.025);
  EXPECT_EQ(pj["body"]["device"]["kind"], "passive_pulley");
  EXPECT_FALSE(pj["body"].contains("levels"));
  const CliResult c = runCli({"export", "--device", "spring-cam", "--height", "1.7", "--weight",
                              "70", "--set", "settings.hinge_start_angle_rad=2.5", "--key-dir",
                              keys, "-o", base + "/cam.json", "--json"});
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
      {{"--task-deg", "170"},
       "task angle 170 deg cannot be reached: beta from -30 to +30 deg puts the PATA between"},
      {{"--task-deg", "120", "--preset", "spring_cam"},
       "does not fit the semi-active device (expected 'motorised')"},
      {{"--task-deg", "120", "--preset", "nope"}, "nope"},
      {{"--task-deg", "120", "--set", "mechanism.gear_ratio=100"},
       "not KEY=VALUE with a key this device accepts"},
      {{"--task-deg", "120", "--set", "model.k=100"},
       "(--set model.k) = '100' is not accepted: expected a value from 1000 to 40000 N/m"},
      {{"--beta-deg", "40"},
       "Rail angle (--beta-deg) = '40' is not accepted: expected a value from -30 to 30 deg"},
      {{},
       "needs the task angle (60 to 170 deg) or the rail angle beta (-30 to 30 deg) [--task-deg or "
       "--beta-deg]"},
      {{"--task-deg", "120", "--set", "controller.kp_A_per_rad=50"},
       "make the position loop unstable"},
      {{"--task-deg", "120", "--set", "levels.peak_torque_Nm=3"},
       "not KEY=VALUE with a key this device accepts"},
      {{"--task-deg", "120", "--set", "controller.kp_A_per_rad=abc"},
       "(--set controller.kp_A_per_rad) = 'abc' is not accepted: expected a decimal number from"},
      {{"--task-deg", "120", "--set", "controller.kp_A_per_rad=500"},
       "Proportional gain (--set controller.kp_A_per_rad) = '500' is not accepted"},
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
