// The one preset reader: the shipped presets, round trips and every kind of bad file.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "exo/common/asset_dir.hpp"
#include "exo/common/check.hpp"
#include "exo/testing/scratch_dir.hpp"
#include "exo/torque/preset.hpp"

using namespace exo;
using namespace exo::torque;

namespace {
const std::string kGood = R"({"format": "exostudio-preset", "version": 1, "name": "t",
  "mechanism": "spring_cam", "title": "T", "description": "D", "source": "S",
  "params": {"k": 13500, "r0": 0.025, "r": 0.010539, "dr": 0.025, "r3": 0.005099,
             "h": 0.010, "w": 0.040596, "l0": 0.020448, "alpha_0": 2.598507}})";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

std::string errorOf(const std::string& text) {
  try {
    parsePreset(text, "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Preset, EveryShippedPresetReadsCleanly) {
  const auto dirs = assetSearchPath(EXOSTUDIO_ASSET_DIR);
  const auto names = listPresetNames(dirs);
  ASSERT_FALSE(names.empty());
  for (const auto& n : names) {
    const Preset p = findPreset(n, dirs);
    EXPECT_EQ(p.name, n);
    EXPECT_TRUE(p.warnings.empty()) << n << ": " << p.warnings.front();
    EXPECT_EQ(makeMechanism(p.mechanism)->findParamsProblem(p.params), "") << n;
  }
}

TEST(Preset, SpringCamPresetIsTheMetadataDefault) {
  const Preset p = findPreset("spring_cam", assetSearchPath(EXOSTUDIO_ASSET_DIR));
  EXPECT_EQ(p.params, makeMechanism("spring_cam")->defaults());
}

TEST(Preset, FormatThenParseRoundTrips) {
  const Preset a = parsePreset(kGood, "good");
  const Preset b = parsePreset(formatPreset(a), "again");
  EXPECT_EQ(a.params, b.params);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
}

TEST(Preset, BadFilesAreReportedClearly) {
  EXPECT_NE(errorOf(replaced(kGood, R"("title": "T", )", "")).find("missing key \"title\""),
            std::string::npos);
  EXPECT_NE(
      errorOf(replaced(kGood, R"("k": 13500)", R"("kk": 13500)")).find("unknown parameter 'kk'"),
      std::string::npos);
  const std::string range = errorOf(replaced(kGood, R"("r": 0.010539)", R"("r": 0.5)"));
  EXPECT_NE(range.find("(r) = 500 mm"), std::string::npos) << range;
  EXPECT_NE(range.find("from 5 to 60 mm"), std::string::npos) << range;
  EXPECT_NE(errorOf(replaced(kGood, R"("mechanism": "spring_cam")", R"("mechanism": "cam")"))
                .find("unknown mechanism 'cam'"),
            std::string::npos);
  const std::string json = errorOf(replaced(kGood, R"("T",)", R"("T")"));
  EXPECT_NE(json.find("not valid JSON"), std::string::npos) << json;
  EXPECT_NE(json.find("line 2"), std::string::npos) << json;
  EXPECT_NE(errorOf(replaced(kGood, R"("version": 1)", R"("version": 2)")).find("version"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(kGood, "exostudio-preset", "other")).find("\"format\""),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(kGood, R"("r3": 0.005099)", R"("r3": 0.02)")).find("invalid"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(kGood, R"("k": 13500)", R"("k": "stiff")")).find("must be a number"),
            std::string::npos);
  EXPECT_NE(errorOf("[1, 2]").find("JSON object"), std::string::npos);
  EXPECT_NE(errorOf("").find("the file is empty"), std::string::npos);
}

TEST(Preset, MissingParameterTakesItsDefaultWithAWarning) {
  const Preset p = parsePreset(replaced(kGood, R"("l0": 0.020448, )", ""), "t");
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("\"l0\" missing"), std::string::npos);
  EXPECT_EQ(p.params[7], makeMechanism("spring_cam")->params()[7].default_value);
}

TEST(Preset, UnknownNameListsTheAvailablePresets) {
  try {
    findPreset("nope", assetSearchPath(EXOSTUDIO_ASSET_DIR));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("spring_cam"), std::string::npos) << e.what();
  }
  EXPECT_THROW(findPreset("/no/such/file.json", {}), InputError);
}

TEST(AssetDir, EnvironmentComesFirst) {
  namespace fs = std::filesystem;
  const fs::path d = exo::testing::scratchDir("asset_env");
  fs::create_directories(d / "presets");
  std::ofstream(d / "presets" / "t.json") << replaced(kGood, R"("name": "t")", R"("name": "t")");
  ::setenv("EXOSTUDIO_ASSETS", d.c_str(), 1);
  const auto dirs = assetSearchPath(EXOSTUDIO_ASSET_DIR);
  ::unsetenv("EXOSTUDIO_ASSETS");
  ASSERT_GE(dirs.size(), 2u);
  EXPECT_EQ(dirs.front(), fs::weakly_canonical(d).string());
  EXPECT_EQ(findPreset("t", dirs).name, "t");
  EXPECT_EQ(findPreset("spring_cam", dirs).name, "spring_cam");  // falls through to the tree
  fs::remove_all(d);
}

TEST(Preset, ADeeplyNestedValueIsRefusedWithAShortMessage) {
  // "version" nested 100 000 deep crashed every preset command (exit 139).
  const std::string deep =
      replaced(kGood, R"("version": 1)",
               "\"version\": " + std::string(100000, '[') + std::string(100000, ']'));
  const std::string e = errorOf(deep);
  EXPECT_NE(e.find("nested deeper than 64 levels"), std::string::npos) << e.substr(0, 300);
  EXPECT_LT(e.size(), 200u);
  // 20 levels parse, and the version is then described, not dumped.
  const std::string twenty = errorOf(replaced(
      kGood, R"("version": 1)", "\"version\": " + std::string(20, '[') + std::string(20, ']')));
  EXPECT_NE(twenty.find("\"version\" is an array"), std::string::npos) << twenty;
}
