#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/hold_window.hpp"

using namespace exo;

namespace {
// 100 Hz trace: a swing (spread > 10 deg per second) for `swing_s`, then a hold near `hold_deg`
// with a +-3 deg tremor.
void makeTrace(double swing_s, double hold_deg, double total_s, std::vector<double>& t,
               std::vector<double>& a) {
  for (int i = 0; i < static_cast<int>(total_s * 100); ++i) {
    const double ti = i / 100.0;
    t.push_back(ti);
    a.push_back(ti < swing_s ? degToRad(30.0 + 60.0 * std::sin(2.0 * ti))
                             : degToRad(hold_deg + 3.0 * std::sin(17.0 * ti)));
  }
}
}  // namespace

TEST(HoldWindow, FirstQuietWindowGivesItsMean) {
  std::vector<double> t, a;
  makeTrace(2.0, 120.0, 5.0, t, a);
  const auto w = findHeldWindow(t, a);
  ASSERT_TRUE(w);
  EXPECT_DOUBLE_EQ(w->start_s, 2.0);  // windows are [0,1), [1,2), [2,3): the third is quiet
  EXPECT_NEAR(radToDeg(w->mean_rad), 120.0, 0.5);
  EXPECT_LT(radToDeg(w->spread_rad), 10.0);
}

TEST(HoldWindow, WindowsAreNonOverlappingNotSliding) {
  // Hold starts at 1.5 s: the window [1,2) mixes swing and hold; the first quiet one is [2,3).
  std::vector<double> t, a;
  makeTrace(1.5, 100.0, 4.0, t, a);
  const auto w = findHeldWindow(t, a);
  ASSERT_TRUE(w);
  EXPECT_DOUBLE_EQ(w->start_s, 2.0);
}

TEST(HoldWindow, SpreadOfTenDegreesOrMoreIsIgnored) {
  std::vector<double> t, a;
  for (int i = 0; i <= 300; ++i) {
    t.push_back(i / 100.0);
    a.push_back(degToRad((i % 100) < 50 ? 90.0 : 100.0));  // exactly 10 deg spread every second
  }
  EXPECT_FALSE(findHeldWindow(t, a));
  EXPECT_TRUE(findHeldWindow(t, a, 1.0, degToRad(10.01)));
}

TEST(HoldWindow, TrailingPartialWindowNeverCounts) {
  std::vector<double> t, a;
  makeTrace(2.0, 90.0, 2.5, t, a);  // quiet only in [2, 2.5)
  EXPECT_FALSE(findHeldWindow(t, a));
}

TEST(HoldWindow, BadTracesAreRejected) {
  EXPECT_THROW(findHeldWindow({0.0, 1.0}, {0.0}), InputError);
  EXPECT_THROW(findHeldWindow({0.0, 2.0, 1.0}, {0.0, 0.0, 0.0}), InputError);
  EXPECT_THROW(findHeldWindow({0.0, std::nan("")}, {0.0, 0.0}), InputError);
  EXPECT_THROW(findHeldWindow({0.0}, {0.0}, 0.0), InputError);
  EXPECT_FALSE(findHeldWindow({}, {}));
}

// D-ONE-15: the rule's words from its numbers, as both front ends show them.
TEST(HoldWindow, TheRuleInWords) {
  EXPECT_EQ(describeHoldWindow(), "1 s");
  EXPECT_EQ(describeHoldRule(), "1 s window held within 10 deg");
  EXPECT_EQ(describeHoldRule("°"), "1 s window held within 10°");
  EXPECT_EQ(describeHoldRule(" deg", 0.5, degToRad(5.0)), "0.5 s window held within 5 deg");
}
