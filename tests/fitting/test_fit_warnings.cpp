// The warnings of a fit (SPEC 9) and its summary: each applies where it should and only there.

#include <gtest/gtest.h>

#include <algorithm>

#include "exo/common/asset_dir.hpp"
#include "exo/common/units.hpp"
#include "exo/fitting/fit.hpp"

using namespace exo;
using namespace exo::fitting;

namespace {
torque::Preset preset(const std::string& name) {
  return torque::findPreset(name, assetSearchPath(EXOSTUDIO_ASSET_DIR));
}

FitRequest request(double height_m, double mass_kg, double task_deg, double tool_kg = 0.0) {
  FitRequest rq;
  rq.wearer.height_m = height_m;
  rq.wearer.mass_kg = mass_kg;
  rq.task_rad = degToRad(task_deg);
  rq.tool_mass_kg = tool_kg;
  return rq;
}

const FitWarning* find(const DeviceFit& f, const std::string& code) {
  const auto it = std::find_if(f.warnings.begin(), f.warnings.end(),
                               [&](const FitWarning& w) { return w.code == code; });
  return it == f.warnings.end() ? nullptr : &*it;
}

std::string codes(const DeviceFit& f) {
  std::string s;
  for (const FitWarning& w : f.warnings) s += w.code + " ";
  return s;
}
}  // namespace

TEST(FitWarnings, SpringCamOutsideItsStatureRange) {
  const DeviceFit f = fitDevice(request(1.60, 60.0, 110.0), preset("spring_cam"));
  const FitWarning* w = find(f, "outside_fit_range");
  ASSERT_NE(w, nullptr) << codes(f);
  EXPECT_FALSE(w->caution);
  EXPECT_NE(w->text.find("1.6"), std::string::npos) << w->text;
  EXPECT_EQ(find(fitDevice(request(1.75, 70.0, 110.0), preset("spring_cam")), "outside_fit_range"),
            nullptr);
}

TEST(FitWarnings, SemiActiveAsksForItsFitMeasures) {
  FitRequest rq = request(1.75, 70.0, 110.0);
  const DeviceFit unmeasured = fitDevice(rq, preset("motorised_hit_sase"));
  ASSERT_NE(find(unmeasured, "fit_not_measured"), nullptr) << codes(unmeasured);
  EXPECT_TRUE(find(unmeasured, "fit_not_measured")->caution);
  rq.back_length_m = 0.70;  // above 66.6 cm
  rq.shoulder_width_m = 0.40;
  const DeviceFit measured = fitDevice(rq, preset("motorised_hit_sase"));
  EXPECT_EQ(find(measured, "fit_not_measured"), nullptr);
  const FitWarning* w = find(measured, "outside_fit_range");
  ASSERT_NE(w, nullptr) << codes(measured);
  EXPECT_NE(w->text.find("back length is 70.0 cm"), std::string::npos) << w->text;
}

TEST(FitWarnings, AHeavyToolLeavesTheAssistLow) {
  const DeviceFit f = fitDevice(request(1.75, 70.0, 110.0, 5.0), preset("motorised_hit_sase"));
  ASSERT_NE(find(f, "assist_low"), nullptr) << codes(f);
  EXPECT_LT(*f.assist_fraction, 0.3);
  EXPECT_EQ(find(fitDevice(request(1.75, 70.0, 110.0), preset("motorised_hit_sase")), "assist_low"),
            nullptr);
}

TEST(FitWarnings, ATaskAboveTheSafetyLimitIsRefusedForTheRopeDevices) {
  // The exoskeleton's centre 20 mm in front of the wearer's, linkage level: the wearer reaches
  // the 170 deg limit at 163.1 deg (exostudio-cli rom --db -20 --phi 0), below a 168 deg task.
  rom::RomDesign design;
  design.db_m = -0.020;
  design.phi_rad = 0.0;
  const FitRequest rq = request(1.75, 70.0, 168.0);
  for (const char* rope : {"pulley_hit_pose", "motorised_hit_sase"}) {
    const DeviceFit f = fitDevice(rq, preset(rope), design);
    EXPECT_FALSE(f.refusal.empty()) << rope;
    EXPECT_NE(find(f, "task_above_safety_limit"), nullptr) << rope;
    EXPECT_NEAR(radToDeg(f.safety.wearer_limit_rad), 163.13, 0.01);
    EXPECT_NE(f.refusal.find("163.1°"), std::string::npos) << f.refusal;
  }
  EXPECT_TRUE(fitDevice(rq, preset("spring_cam"), design).refusal.empty());
  // The default design reaches the limit at 173.6 deg: a 168 deg task is allowed.
  EXPECT_TRUE(fitDevice(rq, preset("pulley_hit_pose")).refusal.empty());
}

TEST(FitWarnings, ATaskBeyondTheArmsReachInTheDeviceIsNamed) {
  // The default shoulder structure lets the arm up to 168.9 deg (its clearance ends it, below
  // the 173.6 deg the safety limit allows): a 170 deg task is out of reach; 165 deg is not.
  const DeviceFit f = fitDevice(request(1.75, 70.0, 170.0), preset("spring_cam"));
  const FitWarning* w = find(f, "task_beyond_rom");
  ASSERT_NE(w, nullptr) << codes(f);
  EXPECT_NE(w->text.find("168.9°"), std::string::npos) << w->text;
  EXPECT_EQ(find(fitDevice(request(1.75, 70.0, 165.0), preset("spring_cam")), "task_beyond_rom"),
            nullptr);
}

TEST(FitWarnings, ATaskOutOfTheRailsReachLeavesBetaAtItsEnd) {
  // HIT-POSE's PATA reaches about 90-150 deg (seed 001): 60 deg is below it.
  const DeviceFit f = fitDevice(request(1.75, 70.0, 60.0), preset("pulley_hit_pose"));
  ASSERT_NE(find(f, "setting_at_limit"), nullptr) << codes(f);
  EXPECT_NEAR(*f.beta_exact_rad, degToRad(30.0), 1e-12);
  EXPECT_EQ(*f.beta_slot, 12);
}

TEST(FitWarnings, AssistAboveTheLoadNamesTheAngles) {
  // A small, light wearer under the spring-cam: its torque is more than such an arm weighs.
  const DeviceFit f = fitDevice(request(1.25, 32.0, 110.0), preset("spring_cam"));
  const FitWarning* w = find(f, "assist_above_load");
  ASSERT_NE(w, nullptr) << codes(f);
  EXPECT_NE(w->text.find("From "), std::string::npos) << w->text;
  EXPECT_NE(w->text.find("push the arm up"), std::string::npos) << w->text;
  EXPECT_FALSE(w->caution);
}

TEST(FitWarnings, PhaseOneTorqueNearTheHangingArmIsACaution) {
  // HIT-POSE's phase-I torque (about 1.8 N m) outweighs an average arm up to about 10 deg: the
  // relaxed arm rests a little forward; that is worth a word, not a warning.
  const DeviceFit f = fitDevice(request(1.75, 70.0, 120.0), preset("pulley_hit_pose"));
  const FitWarning* w = find(f, "assist_above_load");
  ASSERT_NE(w, nullptr) << codes(f);
  EXPECT_TRUE(w->caution);
  EXPECT_NE(w->text.find("rest at about"), std::string::npos) << w->text;
}

TEST(FitWarnings, TheSummaryIsThreeToFiveSentences) {
  for (const std::string& name : fittingPresetNames()) {
    const DeviceFit f = fitDevice(request(1.75, 70.0, 110.0, 2.3), preset(name));
    EXPECT_GE(f.summary.size(), 3u) << name;
    EXPECT_LE(f.summary.size(), 5u) << name;
    for (const std::string& s : f.summary) {
      EXPECT_EQ(s.back(), '.') << s;
      EXPECT_EQ(s.find("seed"), std::string::npos) << "jargon for the wearer: " << s;
    }
    EXPECT_NE(f.summary[1].find("At 110°"), std::string::npos) << f.summary[1];
    EXPECT_NE(f.summary[1].find("2.3 kg tool"), std::string::npos) << f.summary[1];
  }
}
