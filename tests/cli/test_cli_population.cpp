// exostudio-cli population: grid size, fractions, band, CSV and bad input.

#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.hpp"
#include "exo/common/atomic_file.hpp"

TEST(CliPopulation, JsonListsEveryWearerWithFractionAndBand) {
  const CliResult r =
      runCli({"population", "--preset", "spring_cam", "--task-deg", "110", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["command"], "population");
  EXPECT_EQ(j["cells"].size(), 2u * 11u * 16u);
  EXPECT_EQ(j["cells_total"], 352);
  const double assist = j["assist_torque_Nm"].get<double>();
  std::size_t inside = 0;
  for (const auto& c : j["cells"]) {
    const double f = c["assist_fraction"].get<double>();
    EXPECT_NEAR(f, assist / c["load_Nm"].get<double>(), 1e-12);
    EXPECT_EQ(c["inside"].get<bool>(), f >= 0.3 && f <= 0.7);
    inside += c["inside"].get<bool>();
  }
  EXPECT_EQ(j["cells_inside"].get<std::size_t>(), inside);
  EXPECT_EQ(j["inputs"]["band_percent"][1], 70.0);
}

TEST(CliPopulation, BandSexAndGridOptionsAndCsv) {
  const std::string dir = makeTempDir("pop");
  const std::string path = dir + "/pop.csv";
  const CliResult r =
      runCli({"population", "--preset", "spring_cam", "--task-deg", "90", "--band", "50,100",
              "--sex", "f", "--heights", "3", "--masses", "4", "--csv", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("female"), std::string::npos);
  const std::string csv = exo::readFile(path);
  EXPECT_EQ(csv.rfind("height_m,mass_kg,female,load_Nm,assist_fraction,inside\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 12);
  std::filesystem::remove_all(dir);
}

TEST(CliPopulation, BadInputExitsWithTwo) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"population", "--preset", "spring_cam", "--task-deg", "200"},
           {"population", "--preset", "spring_cam", "--band", "70,30"},
           {"population", "--preset", "spring_cam", "--band", "abc"},
           {"population", "--preset", "spring_cam", "--heights", "0"},
           {"population", "--preset", "spring_cam", "--sex", "x"},
           {"population", "--preset", "nope"}}) {
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_NE(r.err.find("error: "), std::string::npos);
  }
}

// The studio's grid steps (populationGridParams): the same grid from the CLI.
TEST(CliPopulation, GridStepsGiveTheSteppedGrid) {
  const CliResult r = runCli({"population", "--preset", "spring_cam", "--height-step-mm", "70",
                              "--mass-step-kg", "2.5", "--sex", "m", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["grid"]["heights"], 8);  // 1.50, 1.57, ..., 1.99 m
  EXPECT_EQ(j["grid"]["masses"], 31);  // 45, 47.5, ..., 120 kg
  EXPECT_NEAR(j["grid"]["height_max_m"].get<double>(), 1.99, 1e-12);
  EXPECT_EQ(j["cells"].size(), 8u * 31u);
  EXPECT_NEAR(j["cells"][1]["mass_kg"].get<double>(), 47.5, 1e-12);
  EXPECT_NEAR(j["cells"][31]["height_m"].get<double>(), 1.57, 1e-12);
  EXPECT_EQ(j["inputs"]["height_step_mm"], 70.0);

  const CliResult bad = runCli({"population", "--preset", "spring_cam", "--height-step-mm", "0.5"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("Stature step (--height-step-mm) = '0.5'"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("from 1 to 500 mm"), std::string::npos) << bad.err;
  const CliResult both =
      runCli({"population", "--preset", "spring_cam", "--heights", "5", "--height-step-mm", "10"});
  EXPECT_EQ(both.exit_code, 2) << both.err;
}
