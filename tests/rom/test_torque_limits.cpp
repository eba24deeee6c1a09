// Zero-torque zones and the 170 deg safety limit on the ROM result.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/rom/kinematics.hpp"
#include "exo/rom/torque_limits.hpp"

using namespace exo;
using namespace exo::rom;

namespace {

// A curve shaped like seed 000's spring-cam: about 1 N m at 0, peak near 105 deg, zero from
// 145 deg on (spring relaxed). 1 deg samples.
void springCamLike(std::vector<double>& th, std::vector<double>& tau) {
  for (int i = 0; i <= 180; ++i) {
    const double deg = i;
    th.push_back(degToRad(deg));
    tau.push_back(deg >= 145.0 ? 0.0 : 1.0 + 9.0 * std::sin(kPi * deg / 145.0 * 0.7241));
  }
}

// The wearer's elevation through the DH product and the wearer's IK (independent of the
// closed form used by calcWearerElevationAtExo).
double elevationByDh(const RomDesign& d, double exo_s) {
  const auto rows = exoDhRows(d, {0.0, exo_s});
  const ShoulderAngles w = solveWearerIk(calcChainPose(rows).translation());
  return std::abs(w.h_rad) < 1e-9 ? w.s_rad : 2 * kPi - w.s_rad;  // past the vertical
}

}  // namespace

TEST(TorqueLimits, ZeroZoneOfASpringCamLikeCurve) {
  std::vector<double> th, tau;
  springCamLike(th, tau);
  const RomDesign d;
  const auto zones = findZeroTorqueZones(d, th, tau, 1e-9);
  ASSERT_EQ(zones.size(), 1u);
  EXPECT_NEAR(zones[0].exo_from_rad, degToRad(145.0), 1e-15);
  EXPECT_NEAR(zones[0].exo_to_rad, degToRad(180.0), 1e-15);
  EXPECT_NEAR(zones[0].wearer_from_rad, elevationByDh(d, degToRad(145.0)), 1e-12);
  EXPECT_NEAR(zones[0].wearer_to_rad, elevationByDh(d, degToRad(180.0)), 1e-12);
  // The CSE sits behind the CSU: above 90 deg the wearer is ahead of the exoskeleton.
  EXPECT_GT(zones[0].wearer_from_rad, zones[0].exo_from_rad);
}

TEST(TorqueLimits, SeveralZonesNoZoneAndAllZero) {
  const RomDesign d;
  const std::vector<double> th = {0.0, 0.5, 1.0, 1.5, 2.0, 2.5};
  const auto two = findZeroTorqueZones(d, th, std::vector<double>{0, 0, 3, 4, 0, 1}, 0.0);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_DOUBLE_EQ(two[0].exo_from_rad, 0.0);
  EXPECT_DOUBLE_EQ(two[0].exo_to_rad, 0.5);
  EXPECT_DOUBLE_EQ(two[1].exo_from_rad, 2.0);
  EXPECT_DOUBLE_EQ(two[1].exo_to_rad, 2.0);
  EXPECT_TRUE(findZeroTorqueZones(d, th, std::vector<double>{1, 2, 3, 4, 5, 6}, 0.5).empty());
  const auto all = findZeroTorqueZones(d, th, std::vector<double>{0.01, -0.01, 0, 0, 0, 0}, 0.02);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_DOUBLE_EQ(all[0].exo_to_rad, 2.5);
}

TEST(TorqueLimits, BadCurvesAreRejectedWithTheField) {
  const RomDesign d;
  const std::vector<double> th = {0.0, 1.0, 2.0};
  auto field = [&](std::vector<double> a, std::vector<double> t, double tol) {
    try {
      findZeroTorqueZones(d, a, t, tol);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  EXPECT_EQ(field(th, {1, 2}, 0.0), "torque_Nm");
  EXPECT_EQ(field({}, {}, 0.0), "torque_Nm");
  EXPECT_EQ(field(th, {1, std::nan(""), 2}, 0.0), "torque_Nm");
  EXPECT_EQ(field({0.0, 2.0, 1.0}, {1, 2, 3}, 0.0), "theta_rad");
  EXPECT_EQ(field({0.0, INFINITY, 1.0}, {1, 2, 3}, 0.0), "theta_rad");
  EXPECT_EQ(field(th, {1, 2, 3}, -1.0), "tol_Nm");
}

TEST(TorqueLimits, SafetyLimitSeenFromTheWearer) {
  // Coincident centres: the wearer's limit is the exoskeleton's 170 deg.
  RomDesign same;
  same.db_m = 0.0;
  const SafetyCheck s0 = calcSafetyCheck(same, calcRomRanges(same, ExoJointLimits{}));
  EXPECT_NEAR(s0.wearer_limit_rad, kSagittalSafetyLimitRad, 1e-12);
  // Chosen design: the wearer reaches 173.56 deg when the exoskeleton is at 170 deg; the arm
  // clearance (168.91 deg) ends the ROM first, so the safety limit does not cut it.
  const RomDesign d;
  const RomRanges r = calcRomRanges(d, ExoJointLimits{});
  const SafetyCheck s = calcSafetyCheck(d, r);
  EXPECT_NEAR(radToDeg(s.wearer_limit_rad), 173.56, 0.01);
  EXPECT_NEAR(s.wearer_limit_rad, elevationByDh(d, kSagittalSafetyLimitRad), 1e-12);
  EXPECT_FALSE(s.limits_rom);
  EXPECT_DOUBLE_EQ(s.sagittal_max_within_rad, r.sagittal_max.angle_rad);
  // Stops opened to 190 deg and a roomy design: now the safety limit is what ends the ROM.
  RomDesign roomy;
  roomy.dv_m = 0.12;
  roomy.phi_rad = degToRad(30.0);
  ExoJointLimits open;
  open.s_max_rad = degToRad(190.0);
  const RomRanges ro = calcRomRanges(roomy, open);
  const SafetyCheck so = calcSafetyCheck(roomy, ro);
  EXPECT_TRUE(so.limits_rom);
  EXPECT_DOUBLE_EQ(so.sagittal_max_within_rad, so.wearer_limit_rad);
}
