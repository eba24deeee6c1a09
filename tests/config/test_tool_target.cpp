// The tool-inclusive target (issue 10, docs/decisions.md D-FIT-10): a fitter may set HIT-SASE's
// level 1 to 50 % of the load at 90 deg with the task's tool at the hand. The export sets the
// levels from it and records it in the wearer record; the validator and the device check the
// levels against the rule the file names; a file without the key is seed 002's rule.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/config/codec.hpp"
#include "exo/config/config_file.hpp"
#include "exo/config/validate.hpp"
#include "exo/project/device_export.hpp"
#include "exo/project/project_file.hpp"
#include "exo/torque/for_wearer.hpp"
#include "exo/torque/motorised.hpp"
#include "fixtures.hpp"

namespace exo::config {
namespace {

TEST(ToolTarget, LevelOneIsHalfTheLoadWithTheTool) {
  const Wearer w = makeWearer({1.75, 70.0});
  const BuiltConfig arm = fixture::exportSemiActive({});
  const BuiltConfig tool = fixture::exportSemiActive({true, 1.0});
  // Level 1's peak is tau_low (the nut travel is solved for it; 1e-6 relative as the validator).
  EXPECT_NEAR(arm.config.levels[0].peak_torque_Nm, calcAssistTarget(w), 1e-6 * calcAssistTarget(w));
  const double with_tool = calcAssistTarget(w, {true, 1.0, {}});
  EXPECT_NEAR(tool.config.levels[0].peak_torque_Nm, with_tool, 1e-6 * with_tool);
  EXPECT_GT(with_tool, 1.5 * calcAssistTarget(w));
  // Recorded only when chosen: a file of seed 002's rule is as before.
  EXPECT_FALSE(arm.config.wearer.target_tool_mass_kg.has_value());
  ASSERT_TRUE(tool.config.wearer.target_tool_mass_kg.has_value());
  EXPECT_DOUBLE_EQ(*tool.config.wearer.target_tool_mass_kg, 1.0);
  EXPECT_FALSE(toBody(arm.config)["wearer"].contains("target_tool_mass_kg"));
  EXPECT_TRUE(validateConfig(arm.config).empty());
  const auto reasons = validateConfig(tool.config);
  EXPECT_TRUE(reasons.empty()) << reasons.front();
}

TEST(ToolTarget, TheFileRoundTripsAndTheDeviceChecksTheRuleItNames) {
  const DeviceConfig tool = fixture::exportSemiActive({true, 1.0}).config;
  const std::string path = fixture::freshDir("tool_target") + "/device.json";
  const ReadResult r = exportAndVerify(path, tool, fixture::testKeys().secret_key);
  ASSERT_TRUE(r.ok()) << (r.messages.empty() ? "" : r.messages.front());
  EXPECT_EQ(*r.config, tool);
  // The same levels without the key: level 1 is no longer the low level of this wearer.
  DeviceConfig dropped = tool;
  dropped.wearer.target_tool_mass_kg.reset();
  const auto reasons = validateConfig(dropped);
  ASSERT_FALSE(reasons.empty());
  bool named = false;
  for (const std::string& s : reasons) named |= s.find("is not the low level") != std::string::npos;
  EXPECT_TRUE(named) << reasons.front();
}

TEST(ToolTarget, TheLoadFractionLimitIsAgainstTheLoadWithTheTool) {
  // 1.5 kg with a 1.75 m, 70 kg wearer: levels 2 and 3 (11.1 and 12.0 N m) are above the arm's
  // own load at 90 deg (10.3 N m) but below the load with the tool (20.3 N m), which is what
  // the target follows. (2 kg would need more spring travel than HIT-SASE has: refused.)
  const DeviceConfig tool = fixture::exportSemiActive({true, 1.5}).config;
  const double arm_load = tool.wearer.load_torque_90deg_Nm;
  EXPECT_GT(tool.levels[2].peak_torque_Nm, arm_load);
  EXPECT_THROW(fixture::exportSemiActive({true, 2.0}), InputError);
  const auto reasons = validateConfig(tool);
  for (const std::string& s : reasons)
    EXPECT_EQ(s.find("max_load_fraction"), std::string::npos) << s;
}

TEST(ToolTarget, TheProjectKeepsTheChoice) {
  Project p;
  p.task.tool_mass_kg = 2.3;
  EXPECT_EQ(assistTargetOf(p), (AssistTarget{false, 0.0}));
  p.target_with_tool = true;
  EXPECT_EQ(assistTargetOf(p), (AssistTarget{true, 2.3}));
  const std::string text = formatProject(p);
  EXPECT_NE(text.find("\"target\": \"arm_and_tool\""), std::string::npos) << text;
  EXPECT_EQ(parseProject(text), p);
  EXPECT_EQ(formatProject(Project{}).find("\"target\""), std::string::npos);  // as before
  // A bad value is named and replaced by seed 002's rule.
  std::string bad = text;
  bad.replace(bad.find("\"arm_and_tool\""), 14, "\"both\"");
  const ProjectRead r = salvageProject(bad);
  EXPECT_FALSE(r.project.target_with_tool);
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].key, "target");
}

}  // namespace
}  // namespace exo::config
