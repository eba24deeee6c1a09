// Trajectory CSV parsing, switch events and built-in scripts.
#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/control/arm_script.hpp"

using namespace exo;
using namespace exo::control;

namespace {
std::string errorOf(const std::string& csv) {
  try {
    parseTrajectoryCsv(csv, "t.csv");
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "trajectory");
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ArmScript, ParsesTheMeasureColumnsInAnyOrderWithExtraColumnsAndComments) {
  const auto t = parseTrajectoryCsv(
      "# from exostudio-cli measure\nframe,shoulder_deg,time_s\n0,10,0\n1,20,0.5\n\n2,40,1.5\n",
      "x");
  ASSERT_EQ(t.time_s.size(), 3u);
  EXPECT_DOUBLE_EQ(t.time_s[2], 1.5);
  EXPECT_NEAR(radToDeg(t.at(0.25)), 15.0, 1e-12);  // linear between samples
  EXPECT_NEAR(radToDeg(t.at(1.0)), 30.0, 1e-12);
  EXPECT_NEAR(radToDeg(t.at(9.0)), 40.0, 1e-12);  // held after the end
  EXPECT_NEAR(radToDeg(t.at(-1.0)), 10.0, 1e-12);
}

TEST(ArmScript, BadCsvNamesTheLineAndTheProblem) {
  EXPECT_NE(errorOf("time,angle\n0,1\n").find("line 1: missing column 'time_s'"),
            std::string::npos);
  EXPECT_NE(errorOf("time_s,shoulder_deg\n0,1\n0.1,abc\n")
                .find("line 3: 'abc' in column 'shoulder_deg' is not a finite number"),
            std::string::npos);
  EXPECT_NE(errorOf("time_s,shoulder_deg\n0,1\n0.1,nan\n").find("line 3"), std::string::npos);
  EXPECT_NE(errorOf("time_s,shoulder_deg\n0,1\n0,2\n").find("does not increase"),
            std::string::npos);
  EXPECT_NE(errorOf("time_s,shoulder_deg\n0,1\n1,250\n").find("outside -90 to 200"),
            std::string::npos);
  EXPECT_NE(errorOf("time_s,shoulder_deg\n0,1\n").find("at least 2"), std::string::npos);
  EXPECT_NE(errorOf("time_s,shoulder_deg\n0,1,2\n").find("3 fields, expected 2"),
            std::string::npos);
  EXPECT_NE(errorOf("").find("expected a header line"), std::string::npos);
  EXPECT_NE(errorOf("time_s,shoulder_deg\n-1,1\n0,1\n").find("negative"), std::string::npos);
  EXPECT_NE(errorOf("time_s,shoulder_deg\n0,1e999\n1,1\n").find("line 2"), std::string::npos);
  EXPECT_THROW(loadTrajectoryCsv("/nonexistent/dir/t.csv"), InputError);
}

// Issue 9: a trajectory cut in the middle of its last row is read with a warning naming the line;
// one saved with a byte-order mark is accepted.
TEST(ArmScript, ACutTrajectoryIsReadWithAWarningNamingTheLine) {
  const auto cut = parseTrajectoryCsv("time_s,shoulder_deg\n0,10\n0.5,20\n1.0,3", "t.csv");
  EXPECT_EQ(cut.time_s.size(), 3u);
  ASSERT_EQ(cut.warnings.size(), 1u);
  EXPECT_EQ(cut.warnings[0],
            "trajectory t.csv line 4: the file ends without a newline after this row: it may be "
            "cut short");
  const auto short_row = parseTrajectoryCsv("time_s,shoulder_deg\n0,10\n0.5,20\n1.0", "t.csv");
  EXPECT_EQ(short_row.time_s.size(), 2u);
  ASSERT_EQ(short_row.warnings.size(), 1u);
  EXPECT_EQ(
      short_row.warnings[0].rfind("trajectory t.csv line 4: 1 field where the header has 2", 0),
      0u);
  const auto bom = parseTrajectoryCsv("\xEF\xBB\xBFtime_s,shoulder_deg\n0,10\n1,20\n", "t.csv");
  EXPECT_EQ(bom.time_s.size(), 2u);
  EXPECT_TRUE(bom.warnings.empty());
}

TEST(ArmScript, ParserNeverCrashesOnGarbage) {
  // Fixed-seed random bytes and mutations of a valid file: only InputError or success.
  std::uint32_t x = 12345u;
  auto next = [&] { return x = x * 1664525u + 1013904223u; };
  const std::string valid = "time_s,shoulder_deg\n0,10\n0.5,20\n1.0,30\n";
  for (int trial = 0; trial < 2000; ++trial) {
    std::string s = valid;
    const int edits = 1 + static_cast<int>(next() % 6);
    for (int k = 0; k < edits; ++k) s[next() % s.size()] = static_cast<char>(next() % 256);
    try {
      const auto t = parseTrajectoryCsv(s, "fuzz");
      for (double v : t.theta_rad) EXPECT_TRUE(std::isfinite(v));
    } catch (const InputError&) {
    }
  }
}

TEST(ArmScript, SwitchEventsParse) {
  const auto e = parseSwitchEvent("12.5=-1");
  EXPECT_DOUBLE_EQ(e.time_s, 12.5);
  EXPECT_EQ(e.mode, -1);
  EXPECT_EQ(parseSwitchEvent(" 3 = 2 ").mode, 2);
  for (const char* bad : {"12.5", "a=1", "1=4", "1=-2", "1=1.5", "-1=1", "nan=1", "1=", "=1"})
    EXPECT_THROW(parseSwitchEvent(bad), InputError) << bad;
}

TEST(ArmScript, BuiltInScriptsAreWellFormed) {
  for (const auto& name : scriptNames()) {
    const Script s = makeScript(name);
    EXPECT_GE(s.arm.duration(), s.duration_s - 1e-9) << name;
    for (std::size_t i = 1; i < s.arm.time_s.size(); ++i)
      ASSERT_GT(s.arm.time_s[i], s.arm.time_s[i - 1]);
    for (const auto& e : s.switches) EXPECT_LT(e.time_s, s.duration_s) << name;
    EXPECT_FALSE(s.description.empty());
  }
  EXPECT_THROW(makeScript("walk"), InputError);
}
