// Two projects compared by meaning, and a value taken from one into the other (the Compare
// view's core, issue 11).

#include <gtest/gtest.h>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/project/device_project.hpp"
#include "exo/project/project_diff.hpp"

using namespace exo;
using namespace exo::config;
using namespace exo::project;

namespace {
Project base() {
  Project p;
  p.wearer = {1.75, 70.0, Sex::Male, SegmentTableId::Winter2009};
  p.mechanism = ProjectMechanism{"pulley", "pulley_hit_pose", {{"beta", 0.0}, {"k", 12000.0}}};
  return p;
}
const ProjectChange* find(const std::vector<ProjectChange>& d, const std::string& path) {
  for (const auto& c : d)
    if (c.change.path == path) return &c;
  return nullptr;
}
}  // namespace

TEST(ProjectDiff, TheSameProjectHasNoDifference) {
  EXPECT_TRUE(diffProjects(base(), base()).empty());
}

TEST(ProjectDiff, FieldsAreNamedWithTheirLabelsAndDisplayUnits) {
  Project b = base();
  b.wearer.height_m = 1.80;
  b.mechanism->params["beta"] = degToRad(5.0);
  b.wearer.table = SegmentTableId::DeLeva1996;
  const auto d = diffProjects(base(), b);
  ASSERT_EQ(d.size(), 3u);
  const ProjectChange* h = find(d, "wearer.height_m");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->label, "Stature (H)");
  EXPECT_EQ(h->change.kind, FieldChange::Kind::Changed);
  EXPECT_EQ(h->change.unit, "m");
  EXPECT_DOUBLE_EQ(h->change.old_value.get<double>(), 1.75);
  EXPECT_DOUBLE_EQ(h->change.new_value.get<double>(), 1.80);
  EXPECT_NE(h->change.text.find("1.75"), std::string::npos) << h->change.text;
  EXPECT_NE(h->change.text.find("+0.05"), std::string::npos) << h->change.text;
  const ProjectChange* beta = find(d, "mechanism.params.beta");
  ASSERT_TRUE(beta);
  EXPECT_EQ(beta->label, "Pulley 3 angle (beta)");
  EXPECT_NE(beta->change.text.find("deg"), std::string::npos) << beta->change.text;  // display
  EXPECT_NE(beta->change.text.find("+5.0"), std::string::npos) << beta->change.text;
  const ProjectChange* table = find(d, "wearer.table");
  ASSERT_TRUE(table);
  EXPECT_EQ(table->label, "Segment table");
}

TEST(ProjectDiff, DifferentMechanismsAreOneChange) {
  Project b = base();
  b.mechanism = ProjectMechanism{"spring_cam", "spring_cam", {}};
  const auto d = diffProjects(base(), b);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].change.path, "mechanism");
  EXPECT_EQ(d[0].label, "Torque generator");
  EXPECT_NE(d[0].change.text.find("pulley_hit_pose → spring_cam"), std::string::npos)
      << d[0].change.text;
  // Taking it brings the whole generator across.
  const Project taken = takeFromOther(base(), b, "mechanism");
  EXPECT_EQ(taken.mechanism, b.mechanism);
  EXPECT_TRUE(diffProjects(taken, b).empty());
}

TEST(ProjectDiff, OneValueIsTakenAcrossAndNothingElse) {
  Project b = base();
  b.wearer.height_m = 1.62;
  b.wearer.mass_kg = 58.0;
  b.controller["kp"] = 2.5;  // only on b's side: an added field
  const Project taken = takeFromOther(base(), b, "wearer.height_m");
  EXPECT_DOUBLE_EQ(taken.wearer.height_m, 1.62);
  EXPECT_DOUBLE_EQ(taken.wearer.mass_kg, 70.0);
  const auto left = diffProjects(taken, b);
  EXPECT_FALSE(find(left, "wearer.height_m"));
  EXPECT_TRUE(find(left, "wearer.mass_kg"));
  const ProjectChange* kp = find(left, "controller.kp");
  ASSERT_TRUE(kp);
  EXPECT_EQ(kp->change.kind, FieldChange::Kind::Added);
  // Taking a field the other side lacks removes it.
  EXPECT_TRUE(takeFromOther(b, base(), "controller.kp").controller.empty());
}

TEST(ProjectDiff, ANonDifferenceOrAnInvalidResultIsRefused) {
  Project b = base();
  b.wearer.height_m = 1.62;
  try {
    takeFromOther(base(), b, "wearer.mass_kg");
    FAIL() << "taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "path");
    EXPECT_NE(std::string(e.what()).find("wearer.mass_kg"), std::string::npos);
  }
}

TEST(ProjectDiff, ADeviceFileComparesByTheFieldsItStores) {
  DeviceConfig d;
  d.device.kind = DeviceKind::PassivePulley;
  d.wearer.spec = {1.62, 58.0, Sex::Female, SegmentTableId::Winter2009};
  PassiveSettings s;
  s.spring_stiffness_N_per_m = 12000.0;
  s.pretension_m = 0.030;
  s.pulley_hole_angle_rad = degToRad(40.0);
  s.beta_rad = degToRad(6.0);
  d.settings = s;
  Project b = base();
  b.task.elbow_flexion_rad = 0.3;  // a device file holds no elbow: the base's stays
  const Project p = projectFromDevice(d, b);
  EXPECT_EQ(p.wearer, d.wearer.spec);
  EXPECT_DOUBLE_EQ(p.task.elbow_flexion_rad, 0.3);
  EXPECT_EQ(p.mechanism->preset, "pulley_hit_pose");
  EXPECT_DOUBLE_EQ(p.mechanism->params.at("beta"), degToRad(6.0));
  EXPECT_DOUBLE_EQ(p.mechanism->params.at("li"), 0.030);
  const auto diff = diffProjects(b, p);
  EXPECT_TRUE(find(diff, "wearer.height_m"));
  EXPECT_TRUE(find(diff, "mechanism.params.beta"));
  EXPECT_FALSE(find(diff, "task.elbow_flexion_rad"));
  // A semi-active file brings its generator kind: one change of the whole generator.
  DeviceConfig semi;
  semi.wearer.spec = d.wearer.spec;
  semi.pata = PataRecord{degToRad(110.0), degToRad(110.0), degToRad(6.39)};
  semi.mechanism = MechanismRecord{};
  const Project q = projectFromDevice(semi, b);
  EXPECT_EQ(q.mechanism->id, "motorised");
  EXPECT_DOUBLE_EQ(q.task.task_angle_rad, degToRad(110.0));
  EXPECT_DOUBLE_EQ(q.mechanism->params.at("beta"), degToRad(6.39));
  EXPECT_TRUE(find(diffProjects(b, q), "mechanism"));
}
