// exostudio-cli mechanism-svg: writes the drawing of any preset; bad input exits 2.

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
  EXPECT_NE(r.out.find("phase I ("), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(path));
}

// Issue 11: --set and the wearer flags as every preset command; beta = 20 deg draws, and
// differently from the preset's beta.
TEST(CliMechanismSvg, SetBetaTwentyDrawsAnotherPicture) {
  const std::string dir = makeTempDir("mechanism_svg_set");
  const CliResult base =
      runCli({"mechanism-svg", "--preset", "pulley_hit_pose", "-o", dir + "/b0.svg", "--json"});
  const CliResult b20 = runCli({"mechanism-svg", "--preset", "pulley_hit_pose", "--set", "beta=20",
                                "-o", dir + "/b20.svg", "--json"});
  ASSERT_EQ(base.exit_code, 0) << base.err;
  ASSERT_EQ(b20.exit_code, 0) << b20.err;
  EXPECT_NE(exo::readFile(dir + "/b0.svg"), exo::readFile(dir + "/b20.svg"));
  const auto j = b20.json();
  EXPECT_EQ(j["inputs"]["sets"][0], "beta=20");
  bool found = false;
  for (const auto& p : j["params"])
    if (p["key"] == "beta") {
      EXPECT_DOUBLE_EQ(p["value"].get<double>(), 20.0);
      found = true;
    }
  EXPECT_TRUE(found);
  EXPECT_NE(j["torque_Nm"].get<double>(), base.json()["torque_Nm"].get<double>());
  EXPECT_NE(j["extension_m"].get<double>(), base.json()["extension_m"].get<double>());
  EXPECT_NE(exo::readFile(dir + "/b20.svg").find("\u03b2 = 20\u00b0"), std::string::npos);
}

TEST(CliMechanismSvg, SpringCamDraws) {
  const std::string dir = makeTempDir("mechanism_svg_cam");
  const CliResult r = runCli({"mechanism-svg", "--preset", "spring_cam", "--angle-deg", "90", "-o",
                              dir + "/cam.svg", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["mechanism"], "spring_cam");
  EXPECT_TRUE(j["phase"].is_null());
  EXPECT_EQ(j["force_arm_name"], "r_1");
  EXPECT_GT(j["extension_m"].get<double>(), 0.0);
  EXPECT_GT(j["torque_Nm"].get<double>(), 5.0);
  const std::string svg = exo::readFile(dir + "/cam.svg");
  for (const char* id : {"id=\"cam\"", "id=\"cable_a\"", "id=\"cable_b\"", "id=\"spring\"",
                         "id=\"force_arm\"", "compression "})
    EXPECT_NE(svg.find(id), std::string::npos) << id;
}

TEST(CliMechanismSvg, WearerSetsTheMotorisedLowLevel) {
  const std::string dir = makeTempDir("mechanism_svg_wearer");
  const CliResult light = runCli({"mechanism-svg", "--preset", "motorised_hit_sase", "--height",
                                  "1.60", "--weight", "50", "-o", dir + "/a.svg", "--json"});
  const CliResult heavy = runCli({"mechanism-svg", "--preset", "motorised_hit_sase", "--height",
                                  "1.90", "--weight", "110", "-o", dir + "/b.svg", "--json"});
  ASSERT_EQ(light.exit_code, 0) << light.err;
  ASSERT_EQ(heavy.exit_code, 0) << heavy.err;
  EXPECT_LT(light.json()["torque_Nm"].get<double>(), heavy.json()["torque_Nm"].get<double>());
  EXPECT_FALSE(light.json()["inputs"]["wearer"].is_null());
}

TEST(CliMechanismSvg, BadSetValueNamesTheKeyAndRange) {
  const std::string dir = makeTempDir("mechanism_svg_badset");
  const CliResult r = runCli(
      {"mechanism-svg", "--preset", "pulley_hit_pose", "--set", "beta=40", "-o", dir + "/x.svg"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--set beta"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("from -30 to 30 deg"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.svg"));
  const CliResult unknown =
      runCli({"mechanism-svg", "--preset", "spring_cam", "--set", "beta=10", "-o", dir + "/y.svg"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("beta"), std::string::npos) << unknown.err;
}

TEST(CliMechanismSvg, BadInputExitsTwo) {
  const std::string dir = makeTempDir("mechanism_svg_bad");
  EXPECT_EQ(runCli({"mechanism-svg", "--angle-deg", "200", "-o", dir + "/x.svg"}).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.svg"));
  EXPECT_EQ(runCli({"mechanism-svg", "--preset", "spring", "-o", dir + "/y.svg"}).exit_code, 2);
  EXPECT_EQ(runCli({"mechanism-svg", "--height", "3", "-o", dir + "/z.svg"}).exit_code, 2);
  EXPECT_NE(runCli({"mechanism-svg", "--angle-deg", "90"}).exit_code, 0);  // -o is required
}

TEST(CliMechanismSvg, UnwritableOutputExitsOne) {
  const CliResult r = runCli({"mechanism-svg", "-o", "/nonexistent_dir_exo/x.svg"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
}
