// Rope geometry of the pulley/wire generator (pulley_geometry.hpp): tangency, phase I moment arm,
// virtual work (dL/dtheta = -L_exo), continuity at the critical angle, seed 002's l_p.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/units.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley.hpp"
#include "exo/torque/pulley_geometry.hpp"

using namespace exo;
using namespace exo::torque;

namespace {

double dist(Vec2 a, Vec2 b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

PulleyGeometry defaults() {
  return pulleyGeometryOf(PulleyMechanism().defaults());
}

}  // namespace

TEST(PulleyGeometry, DefaultLayoutIsValidAtEveryAngle) {
  const PulleyGeometry g = defaults();
  EXPECT_EQ(findPulleyLayoutProblem(g), "");
  for (int d = 0; d <= 180; ++d) {
    const RopeState st = calcRopeState(g, degToRad(d));
    ASSERT_TRUE(st.valid()) << d << " deg: " << st.invalid_reason;
    EXPECT_TRUE(std::isfinite(st.length_m) && std::isfinite(st.moment_arm_m));
  }
}

TEST(PulleyGeometry, TangentPointsLieOnTheirCirclesAndTheRopeIsTangentThere) {
  // 1e-12 m: the construction is exact up to rounding of millimetre-sized numbers.
  const PulleyGeometry g = defaults();
  for (int d = 0; d <= 180; d += 5) {
    const RopeState st = calcRopeState(g, degToRad(d));
    ASSERT_TRUE(st.valid());
    EXPECT_NEAR(dist(st.leave2, st.pulley2), g.radius, 1e-12);
    EXPECT_NEAR(dist(st.enter3, st.pulley3), g.radius, 1e-12);
    EXPECT_NEAR(dist(st.leave3, st.pulley3), g.radius, 1e-12);
    EXPECT_NEAR(dist(st.enter4, st.pulley4), g.radius, 1e-12);
    EXPECT_NEAR(dist(st.anchor, st.pulley2), g.radius, 1e-12);
    const Vec2 end = st.on_bar ? st.bar_in : st.enter3;
    const Vec2 seg{end.x - st.leave2.x, end.y - st.leave2.y};
    const Vec2 rad{st.leave2.x - st.pulley2.x, st.leave2.y - st.pulley2.y};
    EXPECT_NEAR(seg.x * rad.x + seg.y * rad.y, 0.0, 1e-15);  // tangent: perpendicular to radius
    if (st.on_bar) {
      EXPECT_NEAR(std::hypot(st.bar_in.x, st.bar_in.y), g.r3, 1e-12);
      EXPECT_NEAR(std::hypot(st.bar_out.x, st.bar_out.y), g.r3, 1e-12);
    }
  }
}

TEST(PulleyGeometry, WrapAnglesMatchTheTouchingPoints) {
  // The solver gets wraps from direction angles; check them against atan2 of the points.
  const auto ccw = [](Vec2 c, Vec2 a, Vec2 b) {
    double ang = std::atan2(a.y - c.y, a.x - c.x);
    double bng = std::atan2(b.y - c.y, b.x - c.x);
    double d = bng - ang;
    while (d < 0.0) d += 2.0 * kPi;
    return d;
  };
  for (double beta : {-30.0, 0.0, 30.0}) {
    PulleyGeometry g = defaults();
    g.beta = degToRad(beta);
    for (int d = 0; d <= 180; d += 3) {
      const RopeState st = calcRopeState(g, degToRad(d));
      ASSERT_TRUE(st.valid());
      EXPECT_NEAR(st.wrap2_rad, ccw(st.pulley2, st.leave2, st.anchor), 1e-9)
          << d;  // clockwise A' -> leave2
      EXPECT_NEAR(st.wrap3_rad, ccw(st.pulley3, st.enter3, st.leave3), 1e-9) << d;
      if (st.on_bar) {
        EXPECT_NEAR(st.wrap_bar_rad, ccw(Vec2{}, st.bar_in, st.bar_out), 1e-9) << d;
      }
    }
  }
}

TEST(PulleyGeometry, PhaseOneMomentArmIsTheBarRadius) {
  // Seed 001: in phase I the rope lies on the joint bar and L_exo = r3.
  const PulleyGeometry g = defaults();
  const double thc = *calcBarLeaveAngle(g);
  for (double t = 0.0; t < thc; t += degToRad(2.0)) {
    const RopeState st = calcRopeState(g, t);
    ASSERT_TRUE(st.on_bar) << radToDeg(t);
    EXPECT_NEAR(st.moment_arm_m, g.r3, 1e-15);
  }
  EXPECT_FALSE(calcRopeState(g, thc + 1e-6).on_bar);
}

TEST(PulleyGeometry, LengthDerivativeIsMinusTheMomentArm) {
  // Virtual work: dL_A'B'/dtheta = -L_exo. Central differences with h = 1e-6 rad have
  // truncation ~h^2 L''' (< 1e-13 m) and rounding ~1e-16 * 0.1 m / h = 1e-11 m; 1e-9 m bounds both.
  for (double beta : {-30.0, 0.0, 30.0}) {
    PulleyGeometry g = defaults();
    g.beta = degToRad(beta);
    for (RopeExit exit : {RopeExit::GuidePulley, RopeExit::FixedPulley}) {
      g.exit = exit;
      const double h = 1e-6;
      for (double d = 0.5; d < 180.0; d += 2.5) {
        const double t = degToRad(d);
        const double dl =
            (calcRopeState(g, t + h).length_m - calcRopeState(g, t - h).length_m) / (2 * h);
        EXPECT_NEAR(-dl, calcRopeState(g, t).moment_arm_m, 1e-9)
            << "beta " << beta << " theta " << d;
      }
    }
  }
}

TEST(PulleyGeometry, LengthAndMomentArmAreContinuousAtTheCriticalAngle) {
  const PulleyGeometry g = defaults();
  const double thc = *calcBarLeaveAngle(g);
  const RopeState a = calcRopeState(g, thc - 1e-7);
  const RopeState b = calcRopeState(g, thc + 1e-7);
  EXPECT_TRUE(a.on_bar);
  EXPECT_FALSE(b.on_bar);
  EXPECT_NEAR(a.length_m, b.length_m, 1e-8);  // |dL/dtheta| 2e-7 rad < 1e-9 m, plus rounding
  EXPECT_NEAR(a.moment_arm_m, b.moment_arm_m, 1e-8);  // L_exo leaves r3 smoothly
  EXPECT_NEAR(a.wrap_bar_rad, 0.0, 1e-5);
}

TEST(PulleyGeometry, FixedPulleyExitIsSeed002InnerTangent) {
  // l_p = sqrt(d_c^2 - (R2 + R3)^2), d_c = d + R2 + R3, d = r2 (tan 30 + tan beta).
  PulleyGeometry g = defaults();
  g.exit = RopeExit::FixedPulley;
  for (double beta = -30.0; beta <= 30.0; beta += 7.5) {
    g.beta = degToRad(beta);
    const RopeState st = calcRopeState(g, degToRad(100.0));
    ASSERT_TRUE(st.valid());
    const double d = calcPulleyTravel(g.r2, g.beta);
    EXPECT_NEAR(st.exit_length_m, calcInnerTangent(d, g.radius), 1e-12) << beta;
    // d is the pulley's travel along the rail from its beta = -30 deg position.
    EXPECT_NEAR(st.pulley3.y - (-g.r2 * std::tan(degToRad(30.0))), d, 1e-15);
  }
  g.beta = degToRad(-30.0);
  EXPECT_NEAR(calcRopeState(g, 1.0).exit_length_m, 0.0, 1e-12);  // pulleys touch: l_p = 0
}

TEST(PulleyGeometry, OverlappingCirclesAreReportedNotNaN) {
  PulleyGeometry g = defaults();
  g.r1 = 0.009;  // pulley 2 (7 mm) would overlap the 3 mm bar
  EXPECT_NE(findPulleyLayoutProblem(g).find("overlaps the joint bar"), std::string::npos);
  g = defaults();
  g.r2 = 0.030;  // r2 - R = 23 mm < r1 + R = 27 mm
  EXPECT_NE(findPulleyLayoutProblem(g).find("guide rail"), std::string::npos);
}

TEST(PulleyGeometry, Pulley2TurnsWithTheArmAndBackWithAlpha) {
  const PulleyGeometry g = defaults();
  EXPECT_NEAR(calcPulley2Angle(g, 1.0) - calcPulley2Angle(g, 0.5), 0.5, 1e-15);
  PulleyGeometry g2 = g;
  g2.alpha += degToRad(10.0);
  EXPECT_NEAR(calcPulley2Angle(g, 1.0) - calcPulley2Angle(g2, 1.0), degToRad(10.0), 1e-15);
}
