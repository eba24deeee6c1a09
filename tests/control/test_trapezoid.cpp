// Trapezoidal moves: limits, continuity, exact end, closed-form time, re-planning.
#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/control/trapezoid.hpp"

using namespace exo;
using namespace exo::control;

namespace {
const MotionLimits kLim{800.0, 20000.0};

// Samples the profile at 10 kHz; checks limits, continuity of position and velocity, and that
// velocity is the derivative of position (finite differences).
void checkProfile(const TrapezoidProfile& p, double t0) {
  const double dt = 1e-4;
  ProfileSample prev = p.at(t0);
  for (double t = t0 + dt; t <= p.endTime() + 0.01; t += dt) {
    const ProfileSample s = p.at(t);
    EXPECT_LE(std::abs(s.velocity), kLim.max_velocity * (1 + 1e-12));
    EXPECT_LE(std::abs(s.acceleration), kLim.max_acceleration * (1 + 1e-12));
    // Over one step the position changes by the mean velocity (exact for piecewise-constant
    // acceleration within a piece; a piece boundary inside the step costs at most a dt^2 term).
    EXPECT_NEAR(s.position - prev.position, 0.5 * (s.velocity + prev.velocity) * dt,
                kLim.max_acceleration * dt * dt);
    EXPECT_LE(std::abs(s.velocity - prev.velocity), kLim.max_acceleration * dt * (1 + 1e-9));
    prev = s;
  }
  EXPECT_EQ(p.at(p.endTime() + 1.0).position, p.target());
  EXPECT_EQ(p.at(p.endTime() + 1.0).velocity, 0.0);
}
}  // namespace

TEST(Trapezoid, RestToRestMoveTakesTheClosedFormTime) {
  for (double dist : {12566.0, -7000.0, 10.0, -3.0, 0.0}) {  // long (cruise) and short (triangle)
    const auto p = TrapezoidProfile::plan(2.0, 100.0, 0.0, 100.0 + dist, kLim);
    EXPECT_NEAR(p.endTime() - 2.0, calcMoveTime(dist, kLim), 1e-9) << dist;
    checkProfile(p, 2.0);
  }
  // 6 mm of nut travel = 6 spindle turns = 1998 motor turns: 15.03 s at 8000 rpm.
  EXPECT_NEAR(
      calcMoveTime(1998 * 2 * 3.141592653589793, {8000 * 2 * 3.141592653589793 / 60, 20000}),
      14.985 + 837.758 / 20000, 1e-3);
}

TEST(Trapezoid, ReplanningMidMoveKeepsPositionAndVelocityContinuous) {
  const auto a = TrapezoidProfile::plan(0.0, 0.0, 0.0, 5000.0, kLim);
  for (double target : {9000.0, 3000.0, -2000.0, 2.0}) {  // farther, nearer, behind, overshot
    const double t = 3.0;
    const ProfileSample s = a.at(t);
    const auto b = TrapezoidProfile::plan(t, s.position, s.velocity, target, kLim);
    EXPECT_NEAR(b.at(t).position, s.position, 1e-9);
    EXPECT_NEAR(b.at(t).velocity, s.velocity, 1e-9);
    checkProfile(b, t);
    EXPECT_EQ(b.target(), target);
  }
}

TEST(Trapezoid, BadLimitsAreRejected) {
  EXPECT_THROW(TrapezoidProfile::plan(0, 0, 0, 1, {0.0, 1.0}), InputError);
  EXPECT_THROW(TrapezoidProfile::plan(0, 0, 0, 1, {1.0, std::nan("")}), InputError);
}
