// Fitting a wearer: the settings equal the engineer's own calls (solveBetaForPata, the level
// table, the passive settings sheet) for the same inputs, and the numbers the page shows are
// the curve's and the load's.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/asset_dir.hpp"
#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/config/build_config.hpp"
#include "exo/fitting/fit.hpp"
#include "exo/torque/for_wearer.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley_beta.hpp"

using namespace exo;
using namespace exo::fitting;

namespace {
torque::Preset preset(const std::string& name) {
  return torque::findPreset(name, assetSearchPath(EXOSTUDIO_ASSET_DIR));
}

FitRequest request(double task_deg = 110.0, double tool_kg = 0.0) {
  FitRequest rq;
  rq.wearer.height_m = 1.75;
  rq.wearer.mass_kg = 70.0;
  rq.tool_mass_kg = tool_kg;
  rq.task_rad = degToRad(task_deg);
  return rq;
}
}  // namespace

TEST(Fit, MotorisedBetaIsSolveBetaForTheWearer) {
  const FitRequest rq = request(110.0);
  const torque::Preset p = preset("motorised_hit_sase");
  const DeviceFit f = fitDevice(rq, p);
  ASSERT_TRUE(f.refusal.empty()) << f.refusal;
  const auto mech = torque::makeMechanism("motorised");
  const torque::ParamValues set =
      torque::setForWearer("motorised", makeWearer(rq.wearer), p.params);
  const torque::BetaSolution s = torque::solveBetaForPata(*mech, set, rq.task_rad);
  ASSERT_TRUE(f.beta_rad.has_value());
  EXPECT_DOUBLE_EQ(*f.beta_rad, s.beta_rad);  // the same call on the same set: bit for bit
  EXPECT_NEAR(f.pata_rad, rq.task_rad, degToRad(0.05));  // bisection to 0.01 deg, peak refined
}

TEST(Fit, MotorisedShowsEveryLevelWithItsMotorTarget) {
  const FitRequest rq = request(110.0);
  const torque::Preset p = preset("motorised_hit_sase");
  const DeviceFit f = fitDevice(rq, p);
  ASSERT_EQ(f.levels.size(), 3u);
  const Wearer w = makeWearer(rq.wearer);
  const torque::MotorisedLevels t = torque::calcLevelTable(w, *f.beta_rad, f.values);
  for (int i = 0; i < 3; ++i) {
    const LevelFit& l = f.levels[static_cast<std::size_t>(i)];
    const torque::MotorLevel& row = t.levels[static_cast<std::size_t>(i + 1)];
    EXPECT_EQ(l.level, i + 1);
    EXPECT_EQ(l.encoder_counts, row.encoder_counts);
    EXPECT_DOUBLE_EQ(l.nut_travel_m, row.nut_travel_m);
    EXPECT_DOUBLE_EQ(l.peak_torque_Nm, row.peak_torque_Nm);
    EXPECT_DOUBLE_EQ(l.pata_rad, row.pata_rad);
  }
  // Level 1 is the target (tau_low); each level above adds 6 mm of nut travel and more torque.
  EXPECT_NEAR(f.levels[0].peak_torque_Nm, f.target_arm_Nm, 0.01 * f.target_arm_Nm);
  EXPECT_GT(f.levels[1].peak_torque_Nm, f.levels[0].peak_torque_Nm);
  EXPECT_GT(f.levels[2].peak_torque_Nm, f.levels[1].peak_torque_Nm);
  EXPECT_NEAR(f.levels[1].nut_travel_m - f.levels[0].nut_travel_m, 0.006, 1e-12);
  // More pretension moves the peak of K (dL + c) L_exo towards L_exo's own peak: later
  // (docs/decisions.md D-FIT-2).
  EXPECT_GT(f.levels[1].pata_rad, f.levels[0].pata_rad);
  EXPECT_GT(f.levels[2].pata_rad, f.levels[1].pata_rad);
  // The torque at the task angle is the level's curve there.
  EXPECT_NEAR(f.levels[0].assist_at_task_Nm, f.assist_at_task_Nm, 1e-12);
}

TEST(Fit, PulleyRoundsBetaToTheRailSlotAndKeepsTheHole) {
  const FitRequest rq = request(115.0);
  const torque::Preset p = preset("pulley_hit_pose");
  const DeviceFit f = fitDevice(rq, p);
  ASSERT_TRUE(f.beta_exact_rad && f.beta_rad && f.beta_slot && f.pulley_hole);
  EXPECT_LE(std::abs(*f.beta_rad - *f.beta_exact_rad), degToRad(2.5) + 1e-12);
  EXPECT_EQ(*f.beta_slot, config::betaSlotForBeta(*f.beta_rad));
  EXPECT_NEAR(*f.beta_rad, degToRad(-30.0 + 5.0 * static_cast<double>(*f.beta_slot)), 1e-12);
  const auto mech = torque::makeMechanism("pulley");
  EXPECT_EQ(*f.pulley_hole, config::pulleyHoleForAlpha(torque::getParam(*mech, p.params, "alpha")));
  // The rounding's error is the PATA of the set slot against the task.
  EXPECT_NEAR(f.pata_rad, torque::calcPata(*mech, f.values), degToRad(0.01));
  EXPECT_DOUBLE_EQ(f.pata_error_rad, f.pata_rad - rq.task_rad);
  ASSERT_TRUE(f.sheet.has_value());
  EXPECT_EQ(f.sheet->beta_slot, f.beta_slot);
}

TEST(Fit, SpringCamGivesItsSettingsSheet) {
  const torque::Preset p = preset("spring_cam");
  const DeviceFit f = fitDevice(request(110.0), p);
  ASSERT_TRUE(f.sheet.has_value());
  EXPECT_EQ(f.sheet->spring_part,
            config::passiveInputsFromPreset(config::DeviceKind::PassiveSpringCam, p)
                .settings.spring_part);
  EXPECT_FALSE(f.beta_rad.has_value());
  EXPECT_TRUE(f.levels.empty());
}

TEST(Fit, AssistAtTheTaskIsTheCurveAgainstTheLoad) {
  for (const std::string& name : fittingPresetNames()) {
    const FitRequest rq = request(110.0, 1.0);
    const DeviceFit f = fitDevice(rq, preset(name));
    const Wearer w = makeWearer(rq.wearer);
    EXPECT_NEAR(f.load_at_task_Nm, calcLoadTorque(w, loadCaseOf(rq), rq.task_rad), 1e-12) << name;
    ASSERT_TRUE(f.assist_fraction.has_value()) << name;
    EXPECT_NEAR(*f.assist_fraction, f.assist_at_task_Nm / f.load_at_task_Nm, 1e-15) << name;
    // The plotted curve at 110 deg (a grid point: 0.5 deg steps) is the assist at the task.
    const auto i = static_cast<std::size_t>(220);
    EXPECT_NEAR(f.assist.theta_rad[i], rq.task_rad, 1e-12);
    EXPECT_NEAR(f.assist.torque_Nm[i], f.assist_at_task_Nm, 1e-12) << name;
    EXPECT_EQ(f.assist.torque_Nm.size(), f.load.torque_Nm.size());
    EXPECT_TRUE(f.rom.valid) << name;
  }
}

TEST(Fit, TheToolRaisesTheLoadButNotSeed002sTarget) {
  // Issue 10: a 2.3 kg tool takes the peak load from about 7.9 to about 22 N m; the target
  // stays 50 % of the arm alone, and the tool-inclusive target is shown beside it.
  const DeviceFit bare = fitDevice(request(110.0, 0.0), preset("motorised_hit_sase"));
  const DeviceFit tool = fitDevice(request(110.0, 2.3), preset("motorised_hit_sase"));
  EXPECT_DOUBLE_EQ(tool.target_arm_Nm, bare.target_arm_Nm);
  EXPECT_DOUBLE_EQ(bare.target_with_tool_Nm, bare.target_arm_Nm);
  EXPECT_GT(tool.target_with_tool_Nm, 2.0 * tool.target_arm_Nm);
  EXPECT_GT(tool.load_at_task_Nm, 2.0 * bare.load_at_task_Nm);
  EXPECT_NEAR(tool.assist_at_task_Nm, bare.assist_at_task_Nm, 1e-12);  // the setting is the same
}

TEST(Fit, BadInputNamesTheField) {
  FitRequest rq = request();
  rq.wearer.height_m = 3.0;
  try {
    fitDevice(rq, preset("spring_cam"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "height_m");
  }
  rq = request();
  rq.tool_mass_kg = -1.0;
  EXPECT_THROW(fitDevice(rq, preset("spring_cam")), InputError);
}
