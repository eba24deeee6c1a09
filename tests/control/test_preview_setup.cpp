// The preview's default scenario (exo/control/preview_setup.hpp), shared by CLI and studio.

#include <gtest/gtest.h>

#include <algorithm>

#include "exo/control/preview_setup.hpp"

namespace exo::control {
namespace {

TEST(PreviewSetup, TheDefaultScriptIsSeed002sSequenceWithCaptureLevelsAndFreeMode) {
  const auto names = scriptNames();
  ASSERT_NE(std::find(names.begin(), names.end(), kDefaultScript), names.end());
  const Script s = makeScript(kDefaultScript);
  // -1 (capture), then 1 -> 2 -> 3 in this order, and free mode (0) last.
  std::vector<int> modes;
  for (const auto& e : s.switches) modes.push_back(e.mode);
  ASSERT_FALSE(modes.empty());
  EXPECT_EQ(modes.front(), -1);
  EXPECT_EQ(modes.back(), 0);
  const auto one = std::find(modes.begin(), modes.end(), 1);
  ASSERT_NE(one, modes.end());
  ASSERT_GE(modes.end() - one, 3);
  EXPECT_EQ(*(one + 1), 2);
  EXPECT_EQ(*(one + 2), 3);
}

TEST(PreviewSetup, ApplyScriptCopiesTheScenarioAndLeavesTheRest) {
  const Script s = makeScript("levels");
  PreviewInputs in;
  in.output_Hz = 10.0;
  in.loop.kp_A_per_rad = 0.123;
  applyScript(s, in);
  EXPECT_EQ(in.arm.time_s, s.arm.time_s);
  EXPECT_EQ(in.arm.theta_rad, s.arm.theta_rad);
  ASSERT_EQ(in.switches.size(), s.switches.size());
  for (std::size_t i = 0; i < s.switches.size(); ++i) {
    EXPECT_EQ(in.switches[i].time_s, s.switches[i].time_s);
    EXPECT_EQ(in.switches[i].mode, s.switches[i].mode);
  }
  EXPECT_EQ(in.initial_mode, 1);
  EXPECT_EQ(in.duration_s, s.duration_s);
  EXPECT_EQ(in.output_Hz, 10.0);
  EXPECT_EQ(in.loop.kp_A_per_rad, 0.123);
}

}  // namespace
}  // namespace exo::control
