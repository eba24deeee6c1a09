// Sign conventions of the joint angles (SPEC 2, D-IMAGING-2) and the three-point fallback.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/imaging/joint_angles.hpp"

using namespace exo;
using namespace exo::imaging;

TEST(JointAngles, ArmForwardIsPlusNinetyForEitherFacing) {
  const Vec2 down{0, 1};
  EXPECT_NEAR(radToDeg(calcForwardRotation(down, {1, 0}, Facing::Right)), 90.0, 1e-12);
  EXPECT_NEAR(radToDeg(calcForwardRotation(down, {-1, 0}, Facing::Left)), 90.0, 1e-12);
  EXPECT_NEAR(radToDeg(calcForwardRotation(down, {-1, 0}, Facing::Right)), -90.0, 1e-12);
  const JointAngles up = calcJointAngles(down, {0, -1}, {0, -1}, Facing::Right);
  EXPECT_NEAR(radToDeg(up.shoulder_rad), 180.0, 1e-12);  // straight up: 180, not -180
  EXPECT_NEAR(up.elbow_rad, 0.0, 1e-12);
}

TEST(JointAngles, ElbowFlexionTurnsTheForearmForwardLikeTheShoulder) {
  // Upper arm horizontal forward (facing right), forearm straight up: elbow flexed 90.
  const JointAngles a = calcJointAngles({0, 1}, {1, 0}, {0, -1}, Facing::Right);
  EXPECT_NEAR(radToDeg(a.shoulder_rad), 90.0, 1e-12);
  EXPECT_NEAR(radToDeg(a.elbow_rad), 90.0, 1e-12);
}

TEST(JointAngles, WrapRanges) {
  EXPECT_NEAR(radToDeg(wrapShoulderAngle(degToRad(-100.0))), 260.0, 1e-9);
  EXPECT_NEAR(radToDeg(wrapShoulderAngle(degToRad(-90.0))), -90.0, 1e-9);
  EXPECT_NEAR(radToDeg(wrapShoulderAngle(degToRad(270.0))), -90.0, 1e-9);
  EXPECT_NEAR(radToDeg(wrapShoulderAngle(degToRad(190.0))), 190.0, 1e-9);
  EXPECT_NEAR(radToDeg(wrapElbowAngle(degToRad(-180.0))), 180.0, 1e-9);
  EXPECT_NEAR(radToDeg(wrapElbowAngle(degToRad(200.0))), -160.0, 1e-9);
}

TEST(JointAngles, ThreePointsGiveTheAngleAtTheMiddlePoint) {
  EXPECT_NEAR(radToDeg(calcThreePointAngle({0, 10}, {0, 0}, {10, 10})), 45.0, 1e-12);
  // hip below the shoulder, elbow forward and up at 120 deg flexion (facing right)
  const Vec2 shoulder{500, 300}, hip{500, 700};
  const Vec2 elbow{500 + 200 * std::sin(degToRad(120.0)), 300 + 200 * std::cos(degToRad(120.0))};
  EXPECT_NEAR(radToDeg(calcShoulderFromPoints(hip, shoulder, elbow, Facing::Right)), 120.0, 1e-9);
  EXPECT_NEAR(radToDeg(calcShoulderFromPoints(hip, shoulder, elbow, Facing::Left)), 240.0, 1e-9);
  // shoulder-elbow-wrist with a right angle at the elbow
  EXPECT_NEAR(radToDeg(calcElbowFromPoints({0, 0}, {0, 100}, {100, 100}, Facing::Right)), 90.0,
              1e-9);
  EXPECT_NEAR(radToDeg(calcElbowFromPoints({0, 0}, {0, 100}, {-100, 100}, Facing::Right)), -90.0,
              1e-9);
}

TEST(JointAngles, CoincidentPointsAreAnInputError) {
  EXPECT_THROW(calcThreePointAngle({1, 1}, {1, 1}, {5, 5}), InputError);
  EXPECT_THROW(calcShoulderFromPoints({0, 0}, {3, 3}, {3, 3}, Facing::Right), InputError);
  EXPECT_THROW(calcForwardRotation({std::nan(""), 0}, {1, 0}, Facing::Right), InputError);
}

TEST(MarkerSetup, DictionariesIdsAndFacingAreChecked) {
  EXPECT_EQ(findMarkerDictionary("4x4_50").name, "DICT_4X4_50");
  EXPECT_EQ(findMarkerDictionary("dict_aruco_original").size, 1024);
  EXPECT_THROW(findMarkerDictionary("DICT_3X3_9"), InputError);
  MarkerSetup s;
  EXPECT_NO_THROW(checkMarkerSetup(s));
  s.ids = {0, 1, 1};
  EXPECT_THROW(checkMarkerSetup(s), InputError);
  s.ids = {0, 1, 50};  // DICT_4X4_50 has ids 0..49
  try {
    checkMarkerSetup(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "ids");
    EXPECT_NE(std::string(e.what()).find("from 0 to 49"), std::string::npos) << e.what();
  }
  EXPECT_EQ(parseFacing("left"), Facing::Left);
  EXPECT_THROW(parseFacing("up"), InputError);
}
