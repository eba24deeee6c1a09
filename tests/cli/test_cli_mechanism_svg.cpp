// exostudio-cli mechanism-svg: writes the drawing; bad input exits 2.

#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.hpp"
#include "exo/common/atomic_file.hpp"

TEST(CliMechanismSvg, WritesTheDrawingAndReportsThePhase) {
  const std::string dir = makeTempDir("mechanism_svg");
  const std::string path = dir + "/pulley.svg";
  const CliResult r = runCli(
      {"mechanism-svg", "--preset", "pulley_hit_pose", "--angle-deg", "90", "-o", path, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["command"], "mechanism-svg");
  EXPECT_DOUBLE_EQ(j["inputs"]["angle_deg"].get<double>(), 90.0);
  EXPECT_EQ(j["phase"], 2);
  EXPECT_GT(j["torque_Nm"].get<double>(), 0.0);
  const std::string svg = exo::readFile(path);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(svg.size(), j["bytes"].get<std::size_t>());
}

TEST(CliMechanismSvg, MotorisedPresetInPhaseOne) {
  const std::string dir = makeTempDir("mechanism_svg_m");
  const std::string path = dir + "/m.svg";
  const CliResult r =
      runCli({"mechanism-svg", "--preset", "motorised_hit_sase", "--angle-deg", "20", "-o", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("phase I,"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(path));
}

TEST(CliMechanismSvg, BadInputExitsTwo) {
  const std::string dir = makeTempDir("mechanism_svg_bad");
  EXPECT_EQ(runCli({"mechanism-svg", "--angle-deg", "200", "-o", dir + "/x.svg"}).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.svg"));
  EXPECT_EQ(runCli({"mechanism-svg", "--preset", "spring", "-o", dir + "/y.svg"}).exit_code, 2);
  EXPECT_NE(runCli({"mechanism-svg", "--angle-deg", "90"}).exit_code, 0);  // -o is required
}

TEST(CliMechanismSvg, UnwritableOutputExitsOne) {
  const CliResult r = runCli({"mechanism-svg", "-o", "/nonexistent_dir_exo/x.svg"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
}
