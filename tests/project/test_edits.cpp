// Issue 21: the document's named edits change one thing each, and the fitting page's request
// and its project are each other's inverse on what the page shows.

#include <gtest/gtest.h>

#include "exo/common/asset_dir.hpp"
#include "exo/common/units.hpp"
#include "exo/fitting/fit_project.hpp"
#include "exo/project/edits.hpp"
#include "exo/torque/preset.hpp"
#include "exo/torque/pulley.hpp"

using namespace exo;

namespace {
torque::Preset preset(const std::string& name) {
  return torque::findPreset(name, assetSearchPath(EXOSTUDIO_ASSET_DIR));
}
}  // namespace

TEST(Edits, EachChangesOneThing) {
  const project::Project base;
  const torque::Preset pulley = preset("pulley_hit_pose");
  const project::Project with = project::withPreset(base, pulley);
  ASSERT_TRUE(with.mechanism);
  EXPECT_EQ(with.mechanism->id, "pulley");
  EXPECT_EQ(with.mechanism->preset, "pulley_hit_pose");
  EXPECT_EQ(with.mechanism->params.size(), pulley.params.size());
  EXPECT_EQ(with.mechanism->params.at("beta"), pulley.params[torque::pulley_param::kBeta]);
  project::Project back = with;
  back.mechanism.reset();
  EXPECT_TRUE(back == base);  // nothing else changed
  WearerSpec w;
  w.height_m = 1.62;
  EXPECT_EQ(project::withWearer(base, w).wearer.height_m, 1.62);
  EXPECT_TRUE(project::withWearer(base, w).task == base.task);
  LoadCase t;
  t.task_angle_rad = degToRad(95.0);
  EXPECT_EQ(project::withTask(base, t).task.task_angle_rad, degToRad(95.0));
  EXPECT_EQ(project::withController(base, {{"kp", 2.0}}).controller.at("kp"), 2.0);
}

TEST(Edits, TheFittingRequestAndItsProjectAreInverse) {
  project::Project p;
  p.wearer = {1.68, 61.0, Sex::Female, SegmentTableId::DeLeva1996};
  p.task.tool_mass_kg = 1.5;
  p.task.task_angle_rad = degToRad(95.0);
  p.target_with_tool = true;
  fitting::FitRequest measures;
  measures.back_length_m = 0.5;
  const fitting::FitRequest rq = fitting::requestOf(p, measures);
  EXPECT_TRUE(rq.wearer == p.wearer);
  EXPECT_EQ(rq.task_rad, p.task.task_angle_rad);
  EXPECT_EQ(rq.back_length_m, 0.5);  // the page's own measure, kept
  EXPECT_TRUE(fitting::withFit(p, rq) == p);
  // A fit without refusal puts its device into the project at the fitted values.
  const torque::Preset sase = preset("motorised_hit_sase");
  const fitting::DeviceFit f = fitting::fitDevice(rq, sase);
  ASSERT_TRUE(f.refusal.empty()) << f.refusal;
  const project::Project next = fitting::withFit(p, rq, &f, &sase);
  ASSERT_TRUE(next.mechanism);
  EXPECT_EQ(next.mechanism->preset, "motorised_hit_sase");
  EXPECT_EQ(next.mechanism->params.at("beta"), *f.beta_rad);
}
