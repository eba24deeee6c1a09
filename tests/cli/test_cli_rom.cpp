// exostudio-cli rom: text, JSON and CSV output, the torque-curve input, and bad input
// (exit code 2, message on stderr naming the field and range).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "cli_runner.hpp"
#include "exo/common/atomic_file.hpp"

TEST(CliRom, JsonGivesTheChosenDesignsRomBesideTheMeasuredRom) {
  const CliResult r = runCli({"rom", "--phi", "15", "--dv", "80", "--db", "10", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["command"], "rom");
  EXPECT_DOUBLE_EQ(j["inputs"]["phi_deg"].get<double>(), 15.0);
  EXPECT_DOUBLE_EQ(j["inputs"]["dv_mm"].get<double>(), 80.0);
  EXPECT_DOUBLE_EQ(j["inputs"]["db_mm"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(j["inputs"]["exo_s_max_deg"].get<double>(), 170.0);
  EXPECT_TRUE(j["inputs"]["torque_csv"].is_null());
  // Model figures pinned in tests/rom/test_design_sweep.cpp (0.01 deg).
  EXPECT_NEAR(j["simulated"]["sagittal_max"]["angle_deg"].get<double>(), 168.91, 0.01);
  EXPECT_EQ(j["simulated"]["sagittal_max"]["limited_by"], "arm_hits_joint");
  EXPECT_NEAR(j["simulated"]["horizontal_range_deg"].get<double>(), 187.15, 0.01);
  ASSERT_EQ(j["comparison"].size(), 2u);
  EXPECT_EQ(j["comparison"][0]["key"], "sagittal_fe");
  EXPECT_DOUBLE_EQ(j["comparison"][0]["measured_with_device_deg"].get<double>(), 164.46);
  EXPECT_TRUE(j["comparison"][0]["covers"].get<bool>());
  EXPECT_DOUBLE_EQ(j["comparison"][1]["measured_with_device_deg"].get<double>(), 158.28);
  EXPECT_TRUE(j["comparison"][1]["covers"].get<bool>());
  EXPECT_NEAR(j["safety"]["wearer_limit_deg"].get<double>(), 173.56, 0.01);
  EXPECT_FALSE(j["safety"]["limits_rom"].get<bool>());
  EXPECT_TRUE(j["zero_torque_zones"].is_null());
  ASSERT_EQ(j["measured"].size(), 2u);
  EXPECT_EQ(j["measured"][1]["rows"].size(), 6u);
  EXPECT_DOUBLE_EQ(j["measured"][1]["rows"][0]["with_deg"].get<double>(), 150.72);
  EXPECT_EQ(j["envelope"]["theta_h_deg"].size(), 181u);
  EXPECT_DOUBLE_EQ(j["envelope"]["theta_s_max_deg"][90].get<double>(), 168.0);
  EXPECT_EQ(j["grid"]["count_s"], 181);
}

TEST(CliRom, TextShowsSimulatedBesideMeasured) {
  const CliResult r = runCli({"rom"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(
      r.out.find("Sagittal flexion maximum    168.9 deg   164.46 +- 2.21 / 165.13 +- 2.15 deg"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("Horizontal F/E span         187.2 deg   158.28 +- 7.20"),
            std::string::npos);
  EXPECT_NE(r.out.find("Safety limit: exoskeleton 170 deg = wearer 173.6 deg"), std::string::npos);
  EXPECT_NE(r.out.find("External rotation"), std::string::npos);
}

TEST(CliRom, AnUncoveredDesignSaysNo) {
  const CliResult r = runCli({"rom", "--phi", "0", "--dv", "60", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(r.json()["comparison"][0]["covers"].get<bool>());
}

TEST(CliRom, CsvIsTheEnvelopeOrWithCsvMapTheWholeMap) {
  const std::string dir = makeTempDir("rom_csv");
  const CliResult e = runCli({"rom", "--step-deg", "2", "--csv", dir + "/env.csv"});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const std::string env = exo::readFile(dir + "/env.csv");
  EXPECT_EQ(env.rfind("theta_h_deg,theta_s_max_deg\n", 0), 0u);
  EXPECT_EQ(std::count(env.begin(), env.end(), '\n'), 1 + 91);
  const CliResult m =
      runCli({"rom", "--step-deg", "5", "--csv-map", "--json", "--csv", dir + "/map.csv"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NO_THROW(m.json());  // JSON mode prints nothing but the object
  const std::string map = exo::readFile(dir + "/map.csv");
  EXPECT_EQ(map.rfind("theta_h_deg,theta_s_deg,free,cell_code,exo_h_deg,exo_s_deg,slip_mm\n", 0),
            0u);
  EXPECT_EQ(std::count(map.begin(), map.end(), '\n'), 1 + 37 * 37);
  std::filesystem::remove_all(dir);
}

TEST(CliRom, TorqueCurveGivesZeroTorqueZonesInBothAngles) {
  const std::string dir = makeTempDir("rom_torque");
  std::string csv = "angle_deg,torque_Nm\n";
  for (int a = 0; a <= 180; a += 5)
    csv += std::to_string(a) + "," + (a >= 145 ? "0" : "5.5") + "\n";
  exo::writeFileAtomic(dir + "/t.csv", csv);
  const CliResult r = runCli({"rom", "--torque-csv", dir + "/t.csv", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto z = r.json()["zero_torque_zones"];
  ASSERT_EQ(z.size(), 1u);
  EXPECT_NEAR(z[0]["exo_from_deg"].get<double>(), 145.0, 1e-9);
  EXPECT_NEAR(z[0]["exo_to_deg"].get<double>(), 180.0, 1e-9);
  EXPECT_GT(z[0]["wearer_from_deg"].get<double>(), 145.0);  // the CSE sits behind the CSU
  const CliResult t = runCli({"rom", "--torque-csv", dir + "/t.csv"});
  EXPECT_NE(t.out.find("Zero torque: exoskeleton 145.0..180.0 deg = wearer"), std::string::npos)
      << t.out;
  std::filesystem::remove_all(dir);
}

TEST(CliRom, BadInputExitsWithTwoAndNamesTheField) {
  const std::string dir = makeTempDir("rom_bad");
  exo::writeFileAtomic(dir + "/noheader.csv", "1,2\n3,4\n");
  exo::writeFileAtomic(dir + "/nan.csv", "angle_deg,torque_Nm\n0,1\n5,nan\n");
  // More cells than the header (a row with fewer is left out with a warning: D-BAD-CSV-2).
  exo::writeFileAtomic(dir + "/ragged.csv", "angle_deg,torque_Nm\n0,1\n5,1,2\n");
  exo::writeFileAtomic(dir + "/down.csv", "angle_deg,torque_Nm\n5,1\n0,1\n");
  exo::writeFileAtomic(dir + "/empty.csv", "");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"rom", "--phi", "45"}, "(--phi) = '45'"},
      {{"rom", "--phi", "nan"}, "(--phi) = 'nan'"},
      {{"rom", "--dv", "10"}, "(--dv) = '10'"},
      {{"rom", "--db", "100"}, "(--db) = '100'"},
      {{"rom", "--duser", "0"}, "(--duser) = '0'"},
      {{"rom", "--dexo", "-160"}, "(--dexo) = '-160'"},
      {{"rom", "--clearance", "60", "--dv", "50", "--db", "-20", "--phi", "0"}, "arm_clearance_m"},
      {{"rom", "--exo-s-max", "250"}, "(--exo-s-max) = '250'"},
      {{"rom", "--exo-h-min", "10"}, "(--exo-h-min) = '10'"},
      {{"rom", "--step-deg", "0"}, "(--step-deg) = '0'"},
      {{"rom", "--step-deg", "0.01"}, "(--step-deg) = '0.01'"},
      {{"rom", "--zero-tol-Nm", "-1", "--torque-csv", dir + "/down.csv"}, "(--zero-tol-Nm) = '-1'"},
      {{"rom", "--zero-tol-Nm", "nan"}, "(--zero-tol-Nm) = 'nan'"},
      {{"rom", "--torque-csv", dir + "/missing.csv"}, "cannot read"},
      {{"rom", "--torque-csv", dir + "/noheader.csv"}, "missing column 'angle_deg'"},
      {{"rom", "--torque-csv", dir + "/nan.csv"}, "line 3"},
      {{"rom", "--torque-csv", dir + "/ragged.csv"}, "line 3"},
      {{"rom", "--torque-csv", dir + "/down.csv"}, "strictly increasing"},
      {{"rom", "--torque-csv", dir + "/empty.csv"}, "the file is empty"},
      {{"rom", "--phi", "abc"}, "--phi"},
  };
  for (const auto& [args, needle] : cases) {
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << args[1] << " " << args[2] << " " << r.out;
    EXPECT_NE(r.err.find("error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << needle << " / " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  const CliResult r = runCli({"rom", "--dv", "10"});
  EXPECT_NE(r.err.find("Vertical distance (--dv) = '10' is not accepted: expected a value "
                       "from 50 to 120 mm"),
            std::string::npos)
      << r.err;
  std::filesystem::remove_all(dir);
}

TEST(CliRom, HelpListsTheDesignFlagsWithTheirRanges) {
  const CliResult h = runCli({"rom", "--help"});
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("--phi"), std::string::npos);
  EXPECT_NE(h.out.find("(deg); from 0 to 30 deg"), std::string::npos) << h.out;
  EXPECT_NE(h.out.find("--csv-map"), std::string::npos);
}
