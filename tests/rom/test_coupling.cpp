// The coupling of the two chains at the sleeve and the collision rule (D-ROM-3..5): our
// wearer -> exoskeleton direction agrees with seed 001's exoskeleton -> wearer pipeline.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/rom/coupling.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/torque_limits.hpp"

using namespace exo;
using namespace exo::rom;

TEST(Coupling, PaperPipelineAndOursAgree) {
  // Seed 001's Simulation I: exoskeleton FK -> sleeve -> wearer IK. Feeding the wearer angles
  // back through checkWearerPose must give the same exoskeleton angles and sleeve point.
  std::mt19937 rng(2025);
  std::uniform_real_distribution<double> h(degToRad(-85), degToRad(85)),
      s(degToRad(-40), degToRad(165));
  const RomDesign d;
  const ExoJointLimits l;
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const ShoulderAngles exo{h(rng), s(rng)};
    if (std::abs(exo.s_rad - d.phi_rad) < 1e-3) continue;  // on the joint-3 axis theta_h is free
    const Eigen::Vector3d p = calcExoSleeve(d, exo);
    const ShoulderAngles wearer = solveWearerIk(p);
    const PoseCheck c = checkWearerPose(d, l, wearer);
    EXPECT_NE(c.cell, RomCell::ExoHorizontalLimit) << i;
    EXPECT_NE(c.cell, RomCell::ExoSagittalLimit) << i;
    EXPECT_NEAR(c.exo.h_rad, exo.h_rad, 1e-9) << i;
    EXPECT_NEAR(c.exo.s_rad, exo.s_rad, 1e-9) << i;
    EXPECT_NEAR(c.sleeve_distance_m, p.norm(), 1e-12) << i;
    EXPECT_NEAR(c.slip_m, p.norm() - d.duser_m, 1e-12) << i;
    ++checked;
  }
  EXPECT_GT(checked, 2900);
}

TEST(Coupling, CoincidentCentresLeaveTheAnglesUnchanged) {
  // d_b = 0 and D_exo = D_user: the chains coincide in the sagittal plane, no slip anywhere.
  RomDesign d;
  d.db_m = 0.0;
  ExoJointLimits wide{-kPi, kPi, degToRad(-90), degToRad(200)};
  for (double s : {0.1, 0.8, 1.6, 2.4, 2.9}) {
    const PoseCheck c = checkWearerPose(d, wide, {0.0, s});
    EXPECT_NEAR(c.exo.h_rad, 0.0, 1e-12);
    EXPECT_NEAR(c.exo.s_rad, s, 1e-12);
    EXPECT_NEAR(c.slip_m, 0.0, 1e-15);
  }
}

TEST(Coupling, PosteriorCseCompressesTheExoAnglesTowardsNinety) {
  // With the CSE behind the CSU the exoskeleton turns less than the wearer, both below and
  // above 90 deg: the reason a larger d_b enlarges the ROM within fixed joint stops.
  RomDesign d;
  d.db_m = 0.02;
  ExoJointLimits wide{-kPi, kPi, degToRad(-90), degToRad(200)};
  for (double deg : {20.0, 60.0, 120.0, 160.0}) {
    const PoseCheck c = checkWearerPose(d, wide, {0.0, degToRad(deg)});
    EXPECT_LT(std::abs(c.exo.s_rad - kPi / 2), std::abs(degToRad(deg) - kPi / 2)) << deg;
  }
  // Slip: the sleeve point is D_exo - d_b from the CSU with the arm forward, D_exo + d_b with
  // the arm backward (D_user = D_exo here).
  EXPECT_NEAR(checkWearerPose(d, wide, {0.0, kPi / 2}).slip_m, -d.db_m, 1e-15);
  EXPECT_NEAR(checkWearerPose(d, wide, {kPi, kPi / 2}).slip_m, d.db_m, 1e-15);
}

TEST(Coupling, AWearerAngleBeyondTheExoStopCollides) {
  // Seed 001: "the angles of the user cannot be greater than that of the exoskeleton". With a
  // large d_v and phi the arm clears the joint and the sagittal stop is what ends the ROM: its
  // end is exactly the wearer's elevation with the exoskeleton at the stop (paper's pipeline).
  RomDesign d;
  d.dv_m = 0.12;
  d.phi_rad = degToRad(30.0);
  const ExoJointLimits l;
  const RomRanges r = calcRomRanges(d, l);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.sagittal_max.limited_by, RomCell::ExoSagittalLimit);
  EXPECT_NEAR(r.sagittal_max.angle_rad, calcWearerElevationAtExo(d, l.s_max_rad), 1e-9);
  EXPECT_EQ(checkWearerPose(d, l, {0.0, r.sagittal_max.angle_rad + 1e-6}).cell,
            RomCell::ExoSagittalLimit);
  // Horizontal: outward beyond the stop is a horizontal-joint collision.
  EXPECT_EQ(r.horizontal_max.limited_by, RomCell::ExoHorizontalLimit);
  const PoseCheck at = checkWearerPose(d, l, {r.horizontal_max.angle_rad - 1e-9, kPi / 2});
  EXPECT_EQ(at.cell, RomCell::Free);
  EXPECT_NEAR(at.exo.h_rad, l.h_max_rad, 1e-6);
}

TEST(Coupling, TheArmStopsWhereItsAxisIsOneClearanceFromTheJoint) {
  // Chosen design: the clearance ends the sagittal range (D-ROM-5); at the end the distance of
  // the joint centre from the arm axis equals the clearance.
  const RomDesign d;
  const RomRanges r = calcRomRanges(d, ExoJointLimits{});
  ASSERT_EQ(r.sagittal_max.limited_by, RomCell::ArmHitsJoint);
  const double e = r.sagittal_max.angle_rad;
  const Eigen::Vector3d u(0.0, std::sin(e), std::cos(e));
  const Eigen::Vector3d j = calcHorizontalJointCentre(d);
  EXPECT_NEAR((j - j.dot(u) * u).norm(), d.arm_clearance_m, 1e-9);
}

TEST(Coupling, NamesOfTheOutcomes) {
  EXPECT_EQ(toString(RomCell::Free), "free");
  EXPECT_EQ(toString(RomCell::ExoHorizontalLimit), "exo_horizontal_limit");
  EXPECT_EQ(toString(RomCell::ExoSagittalLimit), "exo_sagittal_limit");
  EXPECT_EQ(toString(RomCell::ArmHitsJoint), "arm_hits_joint");
}

TEST(Design, BadValuesNameTheFieldAndTheRange) {
  RomDesign d;
  d.phi_rad = degToRad(45.0);
  try {
    checkRomDesign(d);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "phi_rad");
    EXPECT_NE(std::string(e.what()).find("30"), std::string::npos) << e.what();
  }
  d = RomDesign{};
  d.dv_m = std::nan("");
  EXPECT_THROW(checkRomDesign(d), InputError);
  d = RomDesign{};
  d.arm_clearance_m = 0.060;
  d.dv_m = 0.050;
  d.db_m = -0.02;
  d.phi_rad = 0.0;
  try {
    checkRomDesign(d);  // 60 mm clearance, joint 53.9 mm from the CSU
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "arm_clearance_m");
  }
  ExoJointLimits l;
  l.s_max_rad = degToRad(250.0);
  try {
    checkExoJointLimits(l);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "exo_s_max_rad");
  }
  EXPECT_NO_THROW(checkRomDesign(RomDesign{}));
  EXPECT_NO_THROW(checkExoJointLimits(ExoJointLimits{}));
}

TEST(Design, MetadataDefaultsAreTheStructDefaultsAndInsideTheirRanges) {
  const RomDesign d;
  const std::vector<double> values = {d.phi_rad, d.dv_m,   d.db_m,
                                      d.duser_m, d.dexo_m, d.arm_clearance_m};
  const auto& metas = romDesignParams();
  ASSERT_EQ(metas.size(), values.size());
  for (std::size_t i = 0; i < metas.size(); ++i) {
    EXPECT_DOUBLE_EQ(metas[i].default_value, values[i]) << metas[i].key;
    EXPECT_LE(metas[i].min_value, metas[i].default_value);
    EXPECT_GE(metas[i].max_value, metas[i].default_value);
  }
  const ExoJointLimits l;
  const std::vector<double> lv = {l.h_min_rad, l.h_max_rad, l.s_min_rad, l.s_max_rad};
  const auto& lm = exoJointLimitParams();
  ASSERT_EQ(lm.size(), lv.size());
  for (std::size_t i = 0; i < lm.size(); ++i) EXPECT_DOUBLE_EQ(lm[i].default_value, lv[i]);
  EXPECT_DOUBLE_EQ(l.s_max_rad, kSagittalSafetyLimitRad);
}
