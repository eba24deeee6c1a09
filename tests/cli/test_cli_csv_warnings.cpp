// Issue 9: a CSV cut short is read with a warning that reaches the user: "warning: ..." on stderr
// naming the file and the line, and in the JSON warnings array where the command has one. A
// byte-order mark is accepted.

#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.hpp"
#include "exo/common/atomic_file.hpp"

namespace {
bool hasWarning(const nlohmann::json& warnings, const std::string& text) {
  for (const auto& w : warnings)
    if (w.get<std::string>().find(text) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(CliCsvWarnings, FitWarnsOfABenchFileCutInItsLastRow) {
  const std::string dir = makeTempDir("csv_warn_fit");
  const std::string data = dir + "/bench.csv";
  exo::writeFileAtomic(data,
                       "\xEF\xBB\xBF"
                       "angle_deg,torque_Nm\n0,1.2\n60,6.5\n105,9.9\n150,0\n16");
  const CliResult r =
      runCli({"fit", "--preset", "spring_cam", "--data", data, "--fit", "k", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string line6 = data + ": line 6: 1 field where the header has 2";
  EXPECT_NE(r.err.find("warning: " + line6), std::string::npos) << r.err;
  EXPECT_TRUE(hasWarning(r.json()["warnings"], line6)) << r.out;
  EXPECT_EQ(r.json()["before"]["points"], 4);
  const CliResult text = runCli({"fit", "--preset", "spring_cam", "--data", data, "--fit", "k"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.err.find("warning: " + line6), std::string::npos) << text.err;
  std::filesystem::remove_all(dir);
}

TEST(CliCsvWarnings, PreviewWarnsOfATrajectoryWithoutItsLastNewline) {
  const std::string dir = makeTempDir("csv_warn_preview");
  const std::string path = dir + "/arm.csv";
  exo::writeFileAtomic(path, "time_s,shoulder_deg\n0,20\n0.5,40\n1.0,6");
  const CliResult r = runCli({"preview", "--trajectory", path, "--duration", "1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string line4 = "trajectory " + path + " line 4: the file ends without a newline";
  EXPECT_NE(r.err.find("warning: " + line4), std::string::npos) << r.err;
  EXPECT_TRUE(hasWarning(r.json()["warnings"], line4)) << r.out;
  std::filesystem::remove_all(dir);
}

TEST(CliCsvWarnings, RomWarnsOfATorqueRowCutShort) {
  const std::string dir = makeTempDir("csv_warn_rom");
  const std::string path = dir + "/t.csv";
  exo::writeFileAtomic(path, "angle_deg,torque_Nm\n0,5\n90,5\n120\n180,0\n");
  const CliResult r = runCli({"rom", "--torque-csv", path, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: " + path + ": line 4: 1 field where the header has 2"),
            std::string::npos)
      << r.err;
  (void)r.json();  // stdout is still one JSON object
  std::filesystem::remove_all(dir);
}
