// The passive devices' settings sheets take their values from the mechanism presets
// (D-CONFIG-7): pulley_hit_pose.json for HIT-POSE, spring_cam.json for the Ding device.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/config/build_config.hpp"
#include "exo/torque/mechanism.hpp"
#include "fixtures.hpp"

using namespace exo;
using namespace exo::config;
using namespace exo::project;

TEST(PassiveSheet, PulleySheetIsThePulleyPreset) {
  const torque::Preset& pre = fixture::pulleyPreset();
  const auto mech = torque::makeMechanism("pulley");
  const PassiveInputs in = passiveInputsFromPreset(DeviceKind::PassivePulley, pre);
  const PassiveSettings& s = in.settings;
  EXPECT_EQ(s.spring_stiffness_N_per_m, torque::getParam(*mech, pre.params, "k"));  // 12 N/mm
  EXPECT_EQ(s.pretension_m, torque::getParam(*mech, pre.params, "li"));             // L_i = 30 mm
  EXPECT_EQ(*s.pulley_hole_angle_rad, torque::getParam(*mech, pre.params, "alpha"));
  EXPECT_EQ(*s.beta_rad, torque::getParam(*mech, pre.params, "beta"));
  EXPECT_EQ(*s.pulley_hole, 3);  // alpha = 40 deg
  EXPECT_EQ(*s.beta_slot, 6);    // beta = 0
  EXPECT_EQ(s.spring_part, "3x-4N-per-mm");
  EXPECT_FALSE(s.hinge_start_angle_rad);
  EXPECT_EQ(in.device.model, "HIT-POSE");
  // A preset with another stiffness gives another sheet: the value is not a constant here.
  torque::Preset stiffer = pre;
  stiffer.params = torque::setParam(*mech, pre.params, "k", 15000.0);
  const PassiveInputs in2 = passiveInputsFromPreset(DeviceKind::PassivePulley, stiffer);
  EXPECT_EQ(in2.settings.spring_stiffness_N_per_m, 15000.0);
  EXPECT_EQ(in2.settings.spring_part, "3x-5N-per-mm");
}

TEST(PassiveSheet, SpringCamSheetIsTheSpringCamPreset) {
  const torque::Preset& pre = fixture::springCamPreset();
  const auto mech = torque::makeMechanism("spring_cam");
  const PassiveInputs in = passiveInputsFromPreset(DeviceKind::PassiveSpringCam, pre);
  EXPECT_EQ(in.settings.spring_stiffness_N_per_m,
            torque::getParam(*mech, pre.params, "k"));  // 13.5 N/mm
  EXPECT_EQ(*in.settings.hinge_start_angle_rad, torque::getParam(*mech, pre.params, "alpha_0"));
  EXPECT_NEAR(radToDeg(*in.settings.hinge_start_angle_rad), 148.88, 0.01);  // the fitted alpha_0
  EXPECT_EQ(in.settings.pretension_m, 0.0);
  EXPECT_EQ(in.settings.spring_part, "compression-13.5N-per-mm");
  EXPECT_FALSE(in.settings.pulley_hole);
  EXPECT_FALSE(in.settings.beta_slot);
}

TEST(PassiveSheet, HolesAndSlotsAreNumberedAndOffGridAnglesOrWrongPresetsAreRefused) {
  EXPECT_EQ(pulleyHoleForAlpha(degToRad(20.0)), 1);
  EXPECT_EQ(pulleyHoleForAlpha(degToRad(60.0)), 5);
  EXPECT_EQ(betaSlotForBeta(degToRad(-30.0)), 0);
  EXPECT_EQ(betaSlotForBeta(degToRad(10.0)), 8);
  EXPECT_EQ(betaSlotForBeta(degToRad(30.0)), 12);
  EXPECT_THROW(pulleyHoleForAlpha(degToRad(43.0)), InputError);
  EXPECT_THROW(pulleyHoleForAlpha(degToRad(70.0)), InputError);
  EXPECT_THROW(betaSlotForBeta(degToRad(12.0)), InputError);
  EXPECT_THROW(betaSlotForBeta(degToRad(35.0)), InputError);
  EXPECT_THROW(betaSlotForBeta(std::nan("")), InputError);
  try {
    betaSlotForBeta(degToRad(12.0));
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("settings.beta_rad = 12 deg is not on a rail slot"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(passiveInputsFromPreset(DeviceKind::PassivePulley, fixture::springCamPreset()),
               InputError);
  EXPECT_THROW(passiveInputsFromPreset(DeviceKind::PassiveSpringCam, fixture::pulleyPreset()),
               InputError);
  EXPECT_THROW(passiveInputsFromPreset(DeviceKind::SemiActive, fixture::pulleyPreset()),
               InputError);
  EXPECT_EQ(passivePresetName(DeviceKind::PassivePulley), "pulley_hit_pose");
  EXPECT_EQ(passivePresetName(DeviceKind::PassiveSpringCam), "spring_cam");
}
