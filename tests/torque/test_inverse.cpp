// Inverse design: the bounded Levenberg-Marquardt, the generic fit recovering known parameters,
// and the 1-D solvers for a target peak and a target PATA.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/inverse.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/torque/spring_cam.hpp"

using namespace exo;
using namespace exo::torque;

TEST(LeastSquares, SolvesRosenbrockAndStopsAtAnActiveBound) {
  const ResidualFn rosen = [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    r.resize(2);
    r << 10.0 * (x[1] - x[0] * x[0]), 1.0 - x[0];
    return true;
  };
  Eigen::VectorXd x0(2), lo(2), hi(2);
  x0 << -1.2, 1.0;
  lo << -2.0, -2.0;
  hi << 2.0, 2.0;
  const LsqResult a = solveBoundedLeastSquares(rosen, x0, lo, hi);
  EXPECT_EQ(a.status, LsqStatus::Converged);
  EXPECT_NEAR(a.x[0], 1.0, 1e-6);
  EXPECT_NEAR(a.x[1], 1.0, 1e-6);
  hi << 0.5, 2.0;  // the minimum lies outside: x0 must end on its bound
  const LsqResult b = solveBoundedLeastSquares(rosen, x0, lo, hi);
  EXPECT_DOUBLE_EQ(b.x[0], 0.5);
  EXPECT_NEAR(b.x[1], 0.25, 1e-6);
}

TEST(LeastSquares, RefusedStartIsReported) {
  const ResidualFn bad = [](const Eigen::VectorXd&, Eigen::VectorXd&) { return false; };
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(1), lo = -Eigen::VectorXd::Ones(1),
                  hi = Eigen::VectorXd::Ones(1);
  EXPECT_EQ(solveBoundedLeastSquares(bad, x0, lo, hi).status, LsqStatus::InvalidStart);
}

// A curve the model produced, fitted from a perturbed start, gives back the parameters.
TEST(Fit, RecoversKnownParametersFromAModelCurve) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues truth = m->defaults();
  FitTarget t;
  for (double d = 0.0; d <= 180.0; d += 2.0) t.theta_rad.push_back(degToRad(d));
  t.torque_Nm = m->calcCurve(truth, t.theta_rad).torque_Nm;
  ParamValues start = truth;
  start[kCamR] *= 1.06;
  start[kRollerW] *= 0.96;
  start[kCavityL0] *= 1.1;
  ASSERT_EQ(m->findParamsProblem(start), "");
  const FitResult f = fitParams(*m, start, {"r", "w", "l0"}, t);
  EXPECT_EQ(f.status, LsqStatus::Converged);
  EXPECT_LT(f.rms_Nm, 1e-6);
  EXPECT_NEAR(f.params[kCamR], truth[kCamR], 1e-7);  // 0.1 um
  EXPECT_NEAR(f.params[kRollerW], truth[kRollerW], 1e-7);
  EXPECT_NEAR(f.params[kCavityL0], truth[kCavityL0], 1e-7);
  EXPECT_EQ(f.params[kSpringK], truth[kSpringK]);  // untouched
}

TEST(Fit, FeatureTargetsAlone) {
  const auto m = makeMechanism("spring_cam");
  FitTarget t;
  t.peak_Nm = 9.0;
  t.pata_rad = degToRad(105.0);
  const FitResult f = fitParams(*m, m->defaults(), {"k", "alpha_0"}, t);
  const Peak pk = *calcPeak(*m, f.params);
  EXPECT_NEAR(pk.torque_Nm, 9.0, 1e-6);
  EXPECT_NEAR(radToDeg(pk.angle_rad), 105.0, 1e-5);
}

TEST(Fit, BadRequestsAreInputErrors) {
  const auto m = makeMechanism("spring_cam");
  FitTarget t;
  t.theta_rad = {0.1};
  t.torque_Nm = {1.0};
  EXPECT_THROW(fitParams(*m, m->defaults(), {"nope"}, t), InputError);
  EXPECT_THROW(fitParams(*m, m->defaults(), {}, t), InputError);
  EXPECT_THROW(fitParams(*m, m->defaults(), {"r", "r"}, t), InputError);
  t.theta_rad = {4.0};
  EXPECT_THROW(fitParams(*m, m->defaults(), {"r"}, t), InputError);
  EXPECT_THROW(fitParams(*m, m->defaults(), {"r"}, FitTarget{}), InputError);
}

// Pretension-like use: the cavity l0 sets how far the spring is compressed at the peak.
TEST(Solve1D, CavityForATargetPeakTorque) {
  const auto m = makeMechanism("spring_cam");
  const Solve1DResult s = solveForPeak(*m, m->defaults(), "l0", 8.0);
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_NEAR(calcPeak(*m, s.params)->torque_Nm, 8.0, 1e-8);
  EXPECT_GT(s.value_si, m->defaults()[kCavityL0]);  // more free travel, less compression
}

TEST(Solve1D, HingeStartAngleForATargetPata) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues p = m->defaults();
  const double pata0 = calcPeak(*m, p)->angle_rad;
  const Solve1DResult s = solveForPata(*m, p, "alpha_0", degToRad(100.0));
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_NEAR(radToDeg(calcPeak(*m, s.params)->angle_rad), 100.0, 1e-6);
  // d PATA / d alpha_0 = 1: the shift equals the PATA change.
  EXPECT_NEAR(s.value_si - p[kAlpha0], degToRad(100.0) - pata0, 1e-8);
}

TEST(Solve1D, UnreachableTargetNamesTheReachableRange) {
  const auto m = makeMechanism("spring_cam");
  const Solve1DResult s = solveForPeak(*m, m->defaults(), "l0", 500.0);
  EXPECT_FALSE(s.converged);
  EXPECT_NE(s.message.find("not reachable"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("ranges from"), std::string::npos);
  EXPECT_EQ(s.params, m->defaults());
}
