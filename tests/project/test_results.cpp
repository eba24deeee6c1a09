// The project's derived results: each recomputed only when a part it depends on changed, and
// the same numbers as the core calls they come from.

#include <gtest/gtest.h>

#include "exo/common/asset_dir.hpp"
#include "exo/common/units.hpp"
#include "exo/project/results.hpp"
#include "exo/torque/motorised.hpp"

using namespace exo;
using namespace exo::project;

namespace {
const std::vector<torque::Preset>& presets() {
  static const std::vector<torque::Preset> p = [] {
    std::vector<torque::Preset> out;
    for (const char* name : {"pulley_hit_pose", "motorised_hit_sase", "spring_cam"})
      out.push_back(torque::findPreset(name, assetSearchPath(EXOSTUDIO_ASSET_DIR)));
    return out;
  }();
  return p;
}

project::Project projectWith(const std::string& preset_name) {
  project::Project p;
  for (const auto& preset : presets())
    if (preset.name == preset_name) {
      project::ProjectMechanism m;
      m.id = preset.mechanism;
      m.preset = preset.name;
      p.mechanism = m;
    }
  return p;
}
}  // namespace

TEST(ProjectResults, TheFirstUpdateComputesEverythingOnce) {
  Results r(&presets());
  r.update(projectWith("pulley_hit_pose"));
  EXPECT_EQ(r.counts().load, 1);
  EXPECT_EQ(r.counts().mechanism, 1);
  EXPECT_EQ(r.counts().sensitivities, 1);
  EXPECT_EQ(r.counts().rom, 1);
  EXPECT_TRUE(r.load().error.empty());
  EXPECT_TRUE(r.mechanism().error.empty()) << r.mechanism().error;
  EXPECT_TRUE(r.rom().error.empty());
  EXPECT_GT(r.rom().map.free_fraction, 0.0);
  // Nothing changed: nothing is recomputed.
  r.update(projectWith("pulley_hit_pose"));
  EXPECT_EQ(r.counts().load, 1);
  EXPECT_EQ(r.counts().rom, 1);
  EXPECT_EQ(r.counts().torque_limits, 1);
}

TEST(ProjectResults, ATorqueEditDoesNotRecomputeTheRomMap) {
  Results r(&presets());
  project::Project p = projectWith("pulley_hit_pose");
  r.update(p);
  p.mechanism->params["beta"] = degToRad(10.0);
  r.update(p);
  EXPECT_EQ(r.counts().rom, 1);
  EXPECT_EQ(r.counts().mechanism, 2);
  EXPECT_EQ(r.counts().sensitivities, 2);
  EXPECT_EQ(r.counts().torque_limits, 2);  // the zones moved; mapping them is a few FK/IK calls
  // A ROM edit recomputes the map but neither the load nor the curve.
  p.rom_design.dv_m = 0.1;
  r.update(p);
  EXPECT_EQ(r.counts().rom, 2);
  EXPECT_EQ(r.counts().load, 1);
  EXPECT_EQ(r.counts().mechanism, 2);
  // A controller edit changes nothing the views derive here.
  p.controller["kp_A_per_rad"] = 1.0;
  r.update(p);
  EXPECT_EQ(r.versions().controller, 2u);
  EXPECT_EQ(r.counts().rom, 2);
  EXPECT_EQ(r.counts().mechanism, 2);
}

TEST(ProjectResults, AStatureEditKeepsThePulleysSensitivitiesButNotTheMotorisedOnes) {
  Results pulley(&presets());
  project::Project p = projectWith("pulley_hit_pose");
  pulley.update(p);
  p.wearer.height_m = 1.8;
  pulley.update(p);
  EXPECT_EQ(pulley.counts().load, 2);
  EXPECT_EQ(pulley.counts().sensitivities, 1);  // the pulley's values do not depend on the wearer
  Results motorised(&presets());
  project::Project m = projectWith("motorised_hit_sase");
  motorised.update(m);
  m.wearer.mass_kg = 85.0;
  motorised.update(m);
  EXPECT_EQ(motorised.counts().sensitivities, 2);  // tau_low followed the wearer
  EXPECT_NEAR(motorised.mechanismValues()[torque::motorised_param::kTauLow],
              calcAssistTarget(makeWearer({1.75, 85.0})), 1e-12);
}

TEST(ProjectResults, TorqueLimitsAreTheTorqueZonesAtTheWearersElevation) {
  Results r(&presets());
  r.update(projectWith("spring_cam"));  // zero from about 145 deg (SPEC 4.1)
  ASSERT_FALSE(r.torqueLimits().empty());
  const rom::ZeroTorqueZone& z = r.torqueLimits().back();
  EXPECT_EQ(z.kind, "zero");
  const torque::Zone& tz = r.mechanism().metrics.zones.back();
  EXPECT_DOUBLE_EQ(z.exo_from_rad, tz.from_rad);
  EXPECT_DOUBLE_EQ(z.wearer_from_rad,
                   rom::calcWearerElevationAtExo(project::Project{}.rom_design, tz.from_rad));
}

TEST(ProjectResults, BadInputIsAResultNotAThrow) {
  Results r(&presets());
  project::Project p = projectWith("pulley_hit_pose");
  r.update(p);
  const double last_peak = r.load().peak.torque_Nm;
  p.wearer.height_m = 9.0;
  EXPECT_NO_THROW(r.update(p));
  EXPECT_NE(r.load().error.find("height_m"), std::string::npos) << r.load().error;
  EXPECT_DOUBLE_EQ(r.load().peak.torque_Nm, last_peak);  // the last valid load is kept
  p.wearer.height_m = 1.75;
  p.rom_design.dv_m = -5.0;
  EXPECT_NO_THROW(r.update(p));
  EXPECT_FALSE(r.rom().error.empty());
  project::Project missing = projectWith("pulley_hit_pose");
  missing.mechanism->preset = "nope";
  r.update(missing);
  EXPECT_NE(r.mechanism().error.find("nope"), std::string::npos);
}

// D-ONE-15: the torque view draws the half-load curve and the target where the results say.
TEST(ProjectResults, TheLoadCarriesTheShareCurveAndTheTargetAngle) {
  Results r(&presets());
  r.update(projectWith("motorised_hit_sase"));
  const LoadResult& load = r.load();
  ASSERT_EQ(load.share_Nm.size(), load.torque_Nm.size());
  for (std::size_t i = 0; i < load.torque_Nm.size(); ++i)
    EXPECT_EQ(load.share_Nm[i], kAssistShare * load.torque_Nm[i]);
  EXPECT_EQ(load.target_angle_rad, kAssistReferenceAngleRad);
  EXPECT_DOUBLE_EQ(load.target_torque_Nm, calcAssistTarget(load.wearer));
}
