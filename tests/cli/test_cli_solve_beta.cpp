// exostudio-cli solve-beta: beta for a task angle; unreachable angles exit 2 with the range.

#include <gtest/gtest.h>

#include "cli_runner.hpp"

TEST(CliSolveBeta, JsonGivesBetaForTheTaskAngle) {
  const CliResult r = runCli({"solve-beta", "--task-deg", "120", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["command"], "solve-beta");
  EXPECT_DOUBLE_EQ(j["inputs"]["task_deg"].get<double>(), 120.0);
  EXPECT_EQ(j["inputs"]["preset"], "pulley_hit_pose");
  EXPECT_EQ(j["mechanism"], "pulley");
  EXPECT_NEAR(j["pata_deg"].get<double>(), 120.0, 0.01);
  const double beta = j["beta_deg"].get<double>();
  EXPECT_GT(beta, 0.0);  // 120 deg is below the beta = 0 PATA (122.3 deg)
  EXPECT_LT(beta, 5.0);
  EXPECT_NEAR(j["reachable_deg"][0].get<double>(), 91.6, 0.1);
  EXPECT_NEAR(j["reachable_deg"][1].get<double>(), 149.5, 0.1);
}

TEST(CliSolveBeta, MotorisedPresetAlsoGivesTheNutStroke) {
  const CliResult r =
      runCli({"solve-beta", "--task-deg", "100", "--preset", "motorised_hit_sase", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["mechanism"], "motorised");
  EXPECT_NEAR(j["pata_deg"].get<double>(), 100.0, 0.01);
  EXPECT_GT(j["pulley_travel_m"].get<double>(), 0.0);
  EXPECT_NEAR(j["pata_nut_travel_m"].get<double>(), -j["pulley_travel_m"].get<double>(),
              1e-12);  // delta 45 deg
}

TEST(CliSolveBeta, TextNamesBetaAndTheReachableRange) {
  const CliResult r = runCli({"solve-beta", "--task-deg", "110"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("beta = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("reachable 91.6-149.5 deg"), std::string::npos) << r.out;
}

TEST(CliSolveBeta, UnreachableTaskAngleExitsTwoNamingTheRange) {
  const CliResult r = runCli({"solve-beta", "--task-deg", "165"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("between 91.6 and 149.5 deg"), std::string::npos) << r.err;
  const CliResult low = runCli({"solve-beta", "--task-deg", "45"});
  EXPECT_EQ(low.exit_code, 2);
}

TEST(CliSolveBeta, BadInputExitsTwo) {
  EXPECT_EQ(runCli({"solve-beta", "--task-deg", "200"}).exit_code, 2);
  const CliResult r = runCli({"solve-beta", "--task-deg", "120", "--preset", "nope"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("pulley_hit_pose"), std::string::npos) << r.err;
  EXPECT_NE(runCli({"solve-beta"}).exit_code, 0);  // --task-deg is required
  EXPECT_EQ(runCli({"solve-beta", "--help"}).exit_code, 0);
}
