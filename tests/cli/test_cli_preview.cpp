// exostudio-cli preview: summary in text and JSON, the time series as CSV, recorded
// trajectories, parameter edits, and bad input (exit code 2, message on stderr).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "cli_runner.hpp"
#include "exo/common/atomic_file.hpp"
#include "exo/testing/box_stl.hpp"

TEST(CliPreview, LevelsScriptJsonGivesTransitionsBesideThePaper) {
  const CliResult r =
      runCli({"preview", "--script", "levels", "--height", "1.75", "--weight", "70", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["command"], "preview");
  EXPECT_DOUBLE_EQ(j["inputs"]["height_m"].get<double>(), 1.75);
  EXPECT_EQ(j["inputs"]["source"], "script levels");
  ASSERT_EQ(j["transitions"].size(), 2u);
  for (const auto& t : j["transitions"]) {
    EXPECT_TRUE(t["reached"].get<bool>());
    EXPECT_NEAR(t["to_nut_mm"].get<double>() - t["from_nut_mm"].get<double>(), 6.0, 1e-9);
    EXPECT_GT(t["energy_J"].get<double>(), 0.0);
  }
  EXPECT_EQ(j["paper"]["level_steps"], 2);
  EXPECT_NEAR(j["paper"]["level_step_mm"].get<double>(), 6.0, 1e-3);  // 1 um (see test_preview)
  EXPECT_DOUBLE_EQ(j["paper"]["level_step_power_paper_W"].get<double>(), 1.2);
  EXPECT_GT(j["paper"]["battery_life_paper_method_h"].get<double>(), 0.0);
  EXPECT_TRUE(j["stability"]["stable"].get<bool>());
  EXPECT_FALSE(j["loop_failure"]["failed"].get<bool>());
  EXPECT_EQ(j["levels"]["table"].size(), 3u);
  EXPECT_LT(std::abs(j["energy"]["balance_residual_J"].get<double>()), 1e-4);
  // Level travels and encoder targets are core/torque's level table (1024 lines x 4 counts).
  const auto& lv = j["levels"]["table"];
  EXPECT_NEAR(lv[1]["nut_travel_mm"].get<double>() - lv[0]["nut_travel_mm"].get<double>(), 6.0,
              1e-9);
  EXPECT_EQ(
      lv[1]["motor_target_counts"].get<long long>() - lv[0]["motor_target_counts"].get<long long>(),
      8183808);
  EXPECT_EQ(j["mechanism"]["id"], "motorised");
  EXPECT_GT(j["parameters"]["drive"].size(), 15u);
}

TEST(CliPreview, TextSummaryAndCsvSeries) {
  const std::string dir = makeTempDir("preview_csv");
  const std::string path = dir + "/series.csv";
  const CliResult r = runCli({"preview", "--script", "free", "--output-hz", "10", "--csv", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Captured PATA: none"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Beside seed 002"), std::string::npos);
  EXPECT_NE(r.out.find("paper: 1.2 W"), std::string::npos);
  const std::string csv = exo::readFile(path);
  EXPECT_EQ(
      csv.rfind("time_s,arm_deg,switch_mode,mode,pata_deg,beta_deg,pata_captured,motor_target_rad,",
                0),
      0u);
  EXPECT_NE(csv.find("assist_torque_Nm"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 201);  // 20 s at 10 Hz, both ends
  std::filesystem::remove_all(dir);
}

TEST(CliPreview, RecordedTrajectoryWithSwitchesCapturesThePata) {
  const std::string dir = makeTempDir("preview_traj");
  const std::string path = dir + "/arm.csv";
  std::string csv = "time_s,shoulder_deg\n";
  for (int i = 0; i <= 600; ++i) {  // 6 s at 100 Hz: rise 0.2-1.0 s to 100 deg, hold
    // Windows from 0.08 s (first sample after the 74 ms latency): [0.08, 1.08) holds the rise,
    // [1.08, 2.08) the hold at 100 deg.
    const double t = i / 100.0;
    const double deg = t < 0.2 ? 20.0 : (t < 1.0 ? 20.0 + 100.0 * (t - 0.2) : 100.0);
    csv += std::to_string(t) + "," + std::to_string(deg) + "\n";
  }
  exo::writeFileAtomic(path, csv);
  const CliResult r =
      runCli({"preview", "--trajectory", path, "--switch", "0=-1", "--duration", "5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_NEAR(j["captured_pata_deg"].get<double>(), 100.0, 0.1);
  EXPECT_EQ(j["transitions"][0]["kind"], "pata_rod");
  std::filesystem::remove_all(dir);
}

TEST(CliPreview, ParametersAreListedAndEditable) {
  const CliResult l = runCli({"preview", "--list-params", "--json"});
  ASSERT_EQ(l.exit_code, 0) << l.err;
  bool found = false;
  const auto lj = l.json();
  for (const auto& p : lj["parameters"]["drive"]) {
    EXPECT_NE(p["key"], "gear_ratio");  // the transmission is core/torque's (D-CONTROL-4)
    if (p["key"] == "max_current_A") {
      found = true;
      EXPECT_DOUBLE_EQ(p["value_si"].get<double>(), 1.5);
      EXPECT_NE(p["source"].get<std::string>().find("HIT-SASE"), std::string::npos);
    }
  }
  EXPECT_TRUE(found);
  EXPECT_DOUBLE_EQ(lj["parameters"]["transmission"]["gear_ratio"].get<double>(), 333.0);
  EXPECT_EQ(lj["parameters"]["transmission"]["encoder_counts_per_turn"].get<int>(), 4096);
  // The mechanism block is the motorised preset's parameter set, tau_low the wearer's.
  bool k_found = false;
  for (const auto& p : lj["parameters"]["mechanism"])
    if (p["key"] == "k") {
      k_found = true;
      EXPECT_DOUBLE_EQ(p["value_si"].get<double>(), 12000.0);
    }
  EXPECT_TRUE(k_found);
  // Twice the speed halves the move.
  const CliResult r = runCli({"preview", "--script", "levels", "--duration", "12", "--set",
                              "max_velocity_rad_s=1675.5", "--set", "bus_voltage_V=48", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = r.json()["transitions"][0];
  EXPECT_TRUE(t["reached"].get<bool>());
  // Latency + 6 mm at 16 000 rpm (7.5 s) + v/a for the ramps (0.084 s) + settling against the
  // spring (~50 ms measured): tolerance 0.1 s.
  EXPECT_NEAR(t["duration_s"].get<double>(), 0.074 + 7.5 + 0.084, 0.1);
  // Unstable gains are refused with the stability report, as in the studio (one policy,
  // control::runCheckedPreview): nothing is simulated.
  const CliResult u = runCli({"preview", "--script", "levels", "--duration", "20", "--set",
                              "kp_A_per_rad=-0.5", "--json"});
  EXPECT_EQ(u.exit_code, 2);
  EXPECT_NE(u.err.find("unstable"), std::string::npos) << u.err;
  EXPECT_NE(u.err.find("|z|"), std::string::npos) << u.err;
  // A stiffer spring group (a torque-model parameter) moves the level-1 nut down.
  const CliResult a = runCli({"preview", "--script", "free", "--duration", "1", "--json"});
  const CliResult b =
      runCli({"preview", "--script", "free", "--duration", "1", "--set", "k=24000", "--json"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_LT(b.json()["levels"]["table"][0]["nut_travel_mm"].get<double>(),
            a.json()["levels"]["table"][0]["nut_travel_mm"].get<double>());
}

TEST(CliPreview, APartJoinsTheShoulderEffortAndLevelOne) {
  // A 0.08 kg part at 0.13 m (seed 000's arm link) on the levels script: the arm inertia grows
  // by m d^2, level 1 by half its 0.102 N m at 90 deg, and the CSV carries the wearer's side
  // (D-CONTROL-16, D-PART-8).
  const std::string dir = makeTempDir("cli_preview_part");
  const std::string box = exo::testing::writeBoxStl(dir + "/link.stl", 0, 60, -20, 20, -10, 10);
  const std::vector<std::string> args{"preview", "--script", "levels", "--duration", "2", "--json"};
  auto with_part = args;
  with_part.insert(with_part.end(),
                   {"--part", box + ":upper_arm:0.1:0.08", "--csv", dir + "/series.csv"});
  const CliResult bare = runCli(args), part = runCli(with_part);
  ASSERT_EQ(bare.exit_code, 0) << bare.err;
  ASSERT_EQ(part.exit_code, 0) << part.err;
  const auto a = bare.json(), b = part.json();
  // The box's own inertia (60 x 40 mm) and m d^2 about the shoulder.
  const double inertia = 0.08 * (0.06 * 0.06 + 0.04 * 0.04) / 12.0 + 0.08 * 0.13 * 0.13;
  EXPECT_NEAR(b["shoulder_effort"]["arm_inertia_kgm2"].get<double>() -
                  a["shoulder_effort"]["arm_inertia_kgm2"].get<double>(),
              inertia, 1e-12);
  EXPECT_NEAR(b["target_torque_Nm"].get<double>() - a["target_torque_Nm"].get<double>(),
              0.5 * 9.81 * 0.08 * 0.13, 1e-9);
  EXPECT_GT(b["shoulder_effort"]["unassisted_rms_Nm"].get<double>(),
            a["shoulder_effort"]["unassisted_rms_Nm"].get<double>());
  EXPECT_EQ(b["inputs"]["part"].size(), 1u);
  const std::string csv = exo::readFile(dir + "/series.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",load_torque_Nm,inertial_torque_Nm,shoulder_torque_Nm"), std::string::npos)
      << header;
}

TEST(CliPreview, BadInputExitsWithTwo) {
  const std::string missing = makeTempDir("preview_bad") + "/none.csv";
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"preview", "--script", "walk"},
           {"preview", "--switch", "3"},
           {"preview", "--switch", "3=5"},
           {"preview", "--set", "resistance_ohm=-1"},
           {"preview", "--set", "nonsense=1"},
           {"preview", "--set", "gear_ratio=333"},
           {"preview", "--set", "resistance_ohm=abc"},
           {"preview", "--set", "k=-5"},
           {"preview", "--set", "beta=0.1"},
           {"preview", "--preset", "pulley_hit_pose"},
           {"preview", "--preset", "nope"},
           {"preview", "--height", "1.75"},
           {"preview", "--height", "9", "--weight", "70"},
           {"preview", "--trajectory", missing},
           {"preview", "--trajectory", missing, "--script", "free"},
           {"preview", "--initial-mode", "-1"},
           {"preview", "--duration", "0"},
           {"preview", "--duration", "4000"},
           {"preview", "--output-hz", "0"}}) {
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << args[1] << " " << r.out;
    EXPECT_NE(r.err.find("error: "), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  const CliResult h = runCli({"preview", "--help"});
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("--trajectory"), std::string::npos);
}

// #9: --output-hz 1000 ran at 833 Hz (one sample every 3 periods of the 2500 Hz loop) while the
// JSON said 1000: a rate that is not the loop rate over a whole number is refused, naming the
// nearest two; one that is runs at exactly that rate.
TEST(CliPreview, OutputRateMustDivideTheLoopRate) {
  const CliResult r =
      runCli({"preview", "--script", "free", "--duration", "1", "--output-hz", "1000"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--output-hz"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("= 1000 Hz is not accepted"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("833.33"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1250 Hz"), std::string::npos) << r.err;
  const std::string csv = makeTempDir("preview_rate") + "/series.csv";
  const CliResult ok = runCli({"preview", "--script", "free", "--duration", "1", "--output-hz",
                               "1250", "--csv", csv, "--json"});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_DOUBLE_EQ(ok.json()["inputs"]["output_hz"].get<double>(), 1250.0);
  const std::string text = exo::readFile(csv);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 1251);  // header + 0..1 s at 1250 Hz
}

// #9: preview --set is SI, and so is its message: k=20 is 20 N/m, refused with the SI range
// (it used to read as "0.02 N/mm ... expected 1 to 40 N/mm").
TEST(CliPreview, SetIsSiInItsMessageToo) {
  const CliResult r = runCli({"preview", "--set", "k=20"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("(--set k) = '20' is not accepted: expected a value from 1000 to 40000 N/m"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("N/mm"), std::string::npos) << r.err;
}
