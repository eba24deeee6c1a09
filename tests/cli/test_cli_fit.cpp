// exostudio-cli fit: fit to a measured CSV, write a preset, and bad data files (exit 2).

#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.hpp"
#include "exo/common/atomic_file.hpp"

TEST(CliFit, RecoversTheCavityFromAModelCurveAndWritesAPreset) {
  const std::string dir = makeTempDir("fit");
  const std::string data = dir + "/bench.csv", out = dir + "/refit.json";
  ASSERT_EQ(runCli({"curve", "--preset", "spring_cam", "--step-deg", "2", "--csv", data}).exit_code,
            0);
  const CliResult r = runCli({"fit", "--preset", "spring_cam", "--set", "l0=25", "--data", data,
                              "--fit", "l0", "--out", out, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["command"], "fit");
  EXPECT_EQ(j["status"], "converged");
  EXPECT_GT(j["before"]["rms_Nm"].get<double>(), 0.5);
  // The CSV holds 9 significant digits, so the refit matches to ~1e-8 N m.
  EXPECT_LT(j["after"]["rms_Nm"].get<double>(), 1e-6);
  EXPECT_NEAR(j["params"][7]["value"].get<double>(), 20.448, 1e-4);  // l0 in mm, the preset's
  EXPECT_EQ(j["before"]["points"], 91);
  // The written preset reads back through the curve command.
  const CliResult back = runCli({"curve", "--preset", out, "--json"});
  ASSERT_EQ(back.exit_code, 0) << back.err;
  EXPECT_NEAR(back.json()["params"][7]["value"].get<double>(), 20.448, 1e-4);
  std::filesystem::remove_all(dir);
}

TEST(CliFit, TextReportsBeforeAndAfter) {
  const std::string dir = makeTempDir("fit_text");
  const std::string data = dir + "/bench.csv";
  exo::writeFileAtomic(data, "angle_deg,torque_Nm\n0,1.2\n60,6.5\n105,9.9\n150,0\n");
  const CliResult r = runCli({"fit", "--preset", "spring_cam", "--data", data, "--fit", "k"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("before  RMS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("after   RMS"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(CliFit, BadDataFilesExitWithTwoAndNameTheLine) {
  const std::string dir = makeTempDir("fit_bad");
  const std::string bad = dir + "/bad.csv", nohdr = dir + "/nohdr.csv";
  exo::writeFileAtomic(bad, "angle_deg,torque_Nm\n10,1\n20,x\n");
  exo::writeFileAtomic(nohdr, "10,1\n20,2\n");
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  for (const auto& c : std::vector<Case>{
           {{"fit", "--preset", "spring_cam", "--data", bad, "--fit", "k"}, "line 3: 'x'"},
           {{"fit", "--preset", "spring_cam", "--data", nohdr, "--fit", "k"}, "missing column"},
           {{"fit", "--preset", "spring_cam", "--data", dir + "/none.csv", "--fit", "k"},
            "cannot read"},
           {{"fit", "--preset", "spring_cam", "--data", bad, "--fit", "zz"}, "unknown parameter"},
           {{"fit", "--preset", "spring_cam", "--data", bad}, "--fit"}}) {
    const CliResult r = runCli(c.args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  }
  std::filesystem::remove_all(dir);
}
