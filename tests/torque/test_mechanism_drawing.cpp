// The mechanism drawing (mechanism_drawing.hpp, issue 11): what it draws is what the geometry
// computes. Rope paths end on the geometry's tangent points, the drawn force arm is the moment
// arm, the drawn spring extension is the curve's sqrt(2 E / k), for all three seed devices.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/units.hpp"
#include "exo/torque/mechanism_drawing.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley.hpp"
#include "exo/torque/spring_cam.hpp"

using namespace exo;
using namespace exo::torque;

namespace {

bool hasVertex(const Shape& s, Vec2 p) {
  for (Vec2 q : s.points)
    if (q.x == p.x && q.y == p.y) return true;
  return false;
}

double extensionFromCurve(const Mechanism& m, const ParamValues& p, double theta) {
  const Curve c = m.calcCurve(p, {theta});
  return std::sqrt(2.0 * c.energy_J[0] / p[0]);
}

const std::vector<double> kAngles = {5.0, 20.0, 45.0, 70.0, 90.0, 110.0, 135.0, 160.0, 175.0};

}  // namespace

TEST(MechanismDrawing, RopePathEndsOnTheGeometrysPoints) {
  const PulleyMechanism m;
  const ParamValues p = m.defaults();
  const PulleyGeometry g = pulleyGeometryOf(p);
  for (double deg : kAngles) {
    const MechanismDrawing d = buildMechanismDrawing(m, p, degToRad(deg));
    ASSERT_TRUE(d.valid()) << d.invalid_reason;
    const RopeState st = calcRopeState(g, degToRad(deg));
    const Shape* rope = d.find("rope");
    ASSERT_NE(rope, nullptr);
    EXPECT_EQ(rope->points.front().x, st.anchor.x);
    EXPECT_EQ(rope->points.front().y, st.anchor.y);
    EXPECT_EQ(rope->points.back().x, st.enter4.x);
    EXPECT_EQ(rope->points.back().y, st.enter4.y);
    for (Vec2 q : {st.leave2, st.enter3, st.leave3}) EXPECT_TRUE(hasVertex(*rope, q)) << deg;
    EXPECT_EQ(d.phase, st.on_bar ? 1 : 2) << deg;
    if (st.on_bar) {
      EXPECT_TRUE(hasVertex(*rope, st.bar_in));
      EXPECT_TRUE(hasVertex(*rope, st.bar_out));
    }
    // The drawn rope is as long as L_A'B' (arcs sampled at 3 deg: chords short by < 0.1 %).
    EXPECT_NEAR(calcShapeLength(*rope), st.length_m, st.length_m * 1e-3);
    // Pulleys where the geometry puts them.
    const Shape* p3 = d.find("pulley3");
    ASSERT_NE(p3, nullptr);
    EXPECT_EQ(p3->points[0].y, st.pulley3.y);
    EXPECT_EQ(p3->radius_m, g.radius);
  }
  // Phase I at 20 deg, phase II at 120 deg (the default's critical angle is between).
  EXPECT_EQ(buildMechanismDrawing(m, p, degToRad(20.0)).phase, 1);
  EXPECT_EQ(buildMechanismDrawing(m, p, degToRad(120.0)).phase, 2);
}

TEST(MechanismDrawing, DrawnForceArmIsTheMomentArm) {
  const PulleyMechanism pm;
  const MotorisedMechanism mm;
  for (const Mechanism* m :
       {static_cast<const Mechanism*>(&pm), static_cast<const Mechanism*>(&mm)}) {
    const ParamValues p = m->defaults();
    const PulleyGeometry g = m->id() == "pulley" ? pulleyGeometryOf(p) : motorisedGeometryOf(p);
    for (double deg : kAngles) {
      const MechanismDrawing d = buildMechanismDrawing(*m, p, degToRad(deg));
      ASSERT_TRUE(d.valid()) << m->id() << " " << d.invalid_reason;
      const RopeState st = calcRopeState(g, degToRad(deg));
      const Shape* arm = d.find("force_arm");
      ASSERT_NE(arm, nullptr);
      EXPECT_EQ(arm->kind, ShapeKind::Dimension);
      EXPECT_NEAR(calcShapeLength(*arm), std::abs(st.moment_arm_m), 1e-12) << m->id() << deg;
      EXPECT_EQ(d.force_arm_m, st.moment_arm_m);
      EXPECT_EQ(d.force_arm_name, "L_exo");
    }
  }
}

TEST(MechanismDrawing, RopeSpringExtensionIsTheCurvesAndChangesWithBeta) {
  const PulleyMechanism m;
  ParamValues p = m.defaults();
  for (double deg : kAngles) {
    const double theta = degToRad(deg);
    const MechanismDrawing d = buildMechanismDrawing(m, p, theta);
    const double want = extensionFromCurve(m, p, theta);
    EXPECT_NEAR(d.extension_m, want, 1e-12) << deg;
    // Independently: dL = L_A'B'(theta) - L_A'B'(170 deg) + L_i (seed 001).
    const PulleyGeometry g = pulleyGeometryOf(p);
    const double dl = calcRopeState(g, theta).length_m -
                      calcRopeState(g, kPulleyThetaMax).length_m + p[pulley_param::kLi];
    EXPECT_NEAR(d.extension_m, std::max(0.0, dl), 1e-12) << deg;
    const Shape* dim = d.find("spring_extension");
    ASSERT_NE(dim, nullptr);
    EXPECT_NEAR(calcShapeLength(*dim), want, 1e-12) << deg;
  }
  const MechanismDrawing at0 = buildMechanismDrawing(m, p, degToRad(90.0));
  p[pulley_param::kBeta] = degToRad(20.0);
  const MechanismDrawing at20 = buildMechanismDrawing(m, p, degToRad(90.0));
  ASSERT_TRUE(at20.valid()) << at20.invalid_reason;
  EXPECT_GT(std::abs(at20.extension_m - at0.extension_m), 1e-4);
  EXPECT_NEAR(at20.extension_m, extensionFromCurve(m, p, degToRad(90.0)), 1e-12);
  EXPECT_NEAR(at20.find("pulley3")->points[0].y, p[pulley_param::kR2] * std::tan(degToRad(20.0)),
              1e-15);
  EXPECT_NE(at20.find("spring")->points[0].y, at0.find("spring")->points[0].y);
}

TEST(MechanismDrawing, MotorisedSpringExtensionIsTheCurves) {
  const MotorisedMechanism m;
  const ParamValues p = m.defaults();
  for (double deg : kAngles) {
    const MechanismDrawing d = buildMechanismDrawing(m, p, degToRad(deg));
    ASSERT_TRUE(d.valid()) << d.invalid_reason;
    EXPECT_NEAR(d.extension_m, extensionFromCurve(m, p, degToRad(deg)), 1e-12);
  }
  ParamValues free = p;
  free[motorised_param::kLevel] = 0.0;
  const MechanismDrawing d = buildMechanismDrawing(m, free, degToRad(90.0));
  ASSERT_TRUE(d.valid()) << d.invalid_reason;
  EXPECT_EQ(d.extension_m, 0.0);
  EXPECT_EQ(d.torque_Nm, 0.0);
  EXPECT_NE(d.state.find("free mode"), std::string::npos) << d.state;
}

TEST(MechanismDrawing, SpringCamDrawsCamCablesSpringAndArms) {
  const SpringCam m(SpringCam::Variant::ExactTangent);
  const ParamValues p = m.defaults();
  const CamGeometry g{p[kCamR], p[kCamDr], p[kRollerR3], p[kRollerH], p[kRollerW]};
  for (double deg : kAngles) {
    const double theta = degToRad(deg);
    const MechanismDrawing d = buildMechanismDrawing(m, p, theta);
    ASSERT_TRUE(d.valid()) << deg << " " << d.invalid_reason;
    const CamPose pose = calcCamPose(p, theta);
    ASSERT_TRUE(pose.valid());
    for (const char* role : {"cam", "cable_a", "cable_b", "spring", "spring_extension", "force_arm",
                             "force_arm_b", "hinge", "roller_a", "roller_b"})
      EXPECT_NE(d.find(role), nullptr) << role;
    // The pose puts the hinge at theta (D-TORQUE-1): alpha_0 - |x_2 - x_20| / r_0.
    const double x20 = calcCamCableExact(g, kPi).travel_m;
    const double hinge =
        p[kAlpha0] -
        std::abs(calcCamCableExact(g, kPi - pose.gamma_rad).travel_m - x20) / p[kHingeR0];
    if (theta < p[kAlpha0]) {
      EXPECT_NEAR(hinge, theta, 1e-10) << deg;
    }
    // Cable A: from the fixed point A round the cam to the tangent points it computes.
    const Shape* a = d.find("cable_a");
    EXPECT_TRUE(hasVertex(*a, pose.cable_a.cam_touch));
    EXPECT_TRUE(hasVertex(*a, pose.cable_a.roller_touch));
    // r_1 drawn = the cable's moment arm about O_1 = d x_1 / d gamma.
    EXPECT_NEAR(calcShapeLength(*d.find("force_arm")), std::abs(pose.cable_a.arm_m), 1e-12);
    EXPECT_NEAR(calcShapeLength(*d.find("force_arm_b")), std::abs(pose.cable_b.arm_m), 1e-12);
    EXPECT_EQ(d.force_arm_name, "r_1");
    // The drawn compression is the curve's sqrt(2 E / k) (the curve interpolates: 1e-7 m).
    EXPECT_NEAR(d.extension_m, extensionFromCurve(m, p, theta), 1e-7) << deg;
    EXPECT_NEAR(calcShapeLength(*d.find("spring_extension")), d.extension_m, 1e-12);
    // Torque from the drawn arms: tau = k c r_1 / r_2 r_0 (eq. 4, A-6), as the curve.
    EXPECT_NEAR(d.torque_Nm,
                p[kSpringK] * d.extension_m * pose.arm_a_m / pose.arm_b_m * p[kHingeR0], 1e-5);
  }
  // Above alpha_0 the cam rests and cable B is slack: no compression.
  const MechanismDrawing top = buildMechanismDrawing(m, p, degToRad(175.0));
  EXPECT_EQ(top.extension_m, 0.0);
  EXPECT_NE(top.state.find("at rest"), std::string::npos);
  // The frame does not move with the angle.
  const MechanismDrawing low = buildMechanismDrawing(m, p, degToRad(10.0));
  EXPECT_EQ(low.frame_min.x, top.frame_min.x);
  EXPECT_EQ(low.frame_min.y, top.frame_min.y);
}

TEST(MechanismDrawing, PaperVariantDrawsWithItsOwnArms) {
  const SpringCam m(SpringCam::Variant::PaperFormula);
  const ParamValues p = m.defaults();
  const MechanismDrawing d = buildMechanismDrawing(m, p, degToRad(90.0));
  ASSERT_TRUE(d.valid()) << d.invalid_reason;
  const CamPose pose = calcCamPose(p, degToRad(90.0), true);
  EXPECT_EQ(d.force_arm_m, pose.arm_a_m);
  EXPECT_NEAR(d.extension_m, extensionFromCurve(m, p, degToRad(90.0)), 1e-6);
}

TEST(MechanismDrawing, InvalidInputGivesTheReasonAndNoShapes) {
  const PulleyMechanism m;
  ParamValues p = m.defaults();
  const MechanismDrawing bad_angle = buildMechanismDrawing(m, p, degToRad(200.0));
  EXPECT_FALSE(bad_angle.valid());
  EXPECT_NE(bad_angle.invalid_reason.find("200"), std::string::npos);
  EXPECT_TRUE(bad_angle.shapes.empty());
  p[pulley_param::kR1] = 0.008;  // out of range: the range message names r1
  const MechanismDrawing bad_set = buildMechanismDrawing(m, p, degToRad(90.0));
  EXPECT_FALSE(bad_set.valid());
  EXPECT_NE(bad_set.invalid_reason.find("r1"), std::string::npos) << bad_set.invalid_reason;
  EXPECT_TRUE(bad_set.shapes.empty());
}
