// Spring-cam model (SPEC 4.1): virtual work, the paper's formulas, the interpolated curve
// against direct evaluation, the published behaviour and invalid geometry.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/spring_cam.hpp"
#include "exo/torque/spring_cam_fit.hpp"

using namespace exo;
using namespace exo::torque;

namespace {
CamGeometry presetGeometry() {
  const ParamValues p = makeMechanism("spring_cam")->defaults();
  return {p[kCamR], p[kCamDr], p[kRollerR3], p[kRollerH], p[kRollerW]};
}
}  // namespace

// Virtual work: the exact moment arm equals d x_1 / d gamma. Central difference with step 1e-6
// rad has truncation error ~ h^2 x''' ~ 1e-14 m and rounding ~ 1e-16/1e-6 = 1e-10 m; tolerance
// 1e-8 m (0.1 % of a 10 mm arm would be 1e-5 m, so this is far tighter than needed).
TEST(SpringCam, ExactMomentArmIsTheDerivativeOfTheCableTravel) {
  const CamGeometry g = presetGeometry();
  for (double deg = -30.0; deg <= 250.0; deg += 7.5) {
    const double gamma = degToRad(deg), h = 1e-6;
    const double dx =
        (calcCamCableExact(g, gamma + h).travel_m - calcCamCableExact(g, gamma - h).travel_m) /
        (2.0 * h);
    EXPECT_NEAR(calcCamCableExact(g, gamma).arm_m, dx, 1e-8) << "gamma " << deg;
  }
}

// The appendix's r_1 is the true perpendicular distance (equal to the exact arm), but its x_1
// leaves out the roller wrap, so d x_1 / d gamma differs from r_1: SPEC 4.1 reports 0.3-5 %.
TEST(SpringCam, PaperArmMatchesExactArmButNotItsOwnTravelDerivative) {
  const CamGeometry g{0.025, 0.010, 0.005, 0.040, 0.030};
  double worst = 0.0;
  for (double deg = 0.0; deg <= 180.0; deg += 5.0) {
    const double gamma = degToRad(deg), h = 1e-6;
    const CamCable paper = calcCamCablePaper(g, gamma);
    EXPECT_NEAR(paper.arm_m, calcCamCableExact(g, gamma).arm_m, 1e-12) << deg;
    EXPECT_NEAR(paper.wrap_rad, calcCamCableExact(g, gamma).wrap_rad, 1e-12) << deg;
    const double dx =
        (calcCamCablePaper(g, gamma + h).travel_m - calcCamCablePaper(g, gamma - h).travel_m) /
        (2.0 * h);
    worst = std::max(worst, std::abs(dx / paper.arm_m - 1.0));
  }
  EXPECT_GT(worst, 0.003);
  EXPECT_LT(worst, 0.06);
}

// The curve is interpolated from a 0.75 deg node table; compare with a direct evaluation: solve
// x_2(gamma) for the hinge angle by bisection on the exact cable and evaluate tau there.
// Hermite errors are O(h^3) in the arms, ~1e-7 relative; tolerance 1e-5 relative.
TEST(SpringCam, InterpolatedCurveMatchesDirectEvaluation) {
  const auto mech = makeMechanism("spring_cam");
  const ParamValues p = mech->defaults();
  const CamGeometry g = presetGeometry();
  const double x10 = calcCamCableExact(g, 0.0).travel_m;
  const double x20 = calcCamCableExact(g, kPi).travel_m;
  std::vector<double> thetas;
  for (double d = 1.0; d < 140.0; d += 3.7) thetas.push_back(degToRad(d));
  const Curve c = mech->calcCurve(p, thetas);
  ASSERT_TRUE(c.valid()) << c.invalid_reason;
  for (std::size_t i = 0; i < thetas.size(); ++i) {
    const double travel = p[kHingeR0] * (p[kAlpha0] - thetas[i]);  // x_20 - x_2
    double lo = 0.0, hi = 2.0 * kPi;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (x20 - calcCamCableExact(g, kPi - mid).travel_m < travel ? lo : hi) = mid;
    }
    const double gamma = 0.5 * (lo + hi);
    const CamCable a = calcCamCableExact(g, gamma), b = calcCamCableExact(g, kPi - gamma);
    const double ext = a.travel_m - x10 - p[kCavityL0];
    const double tau = ext > 0.0 ? p[kSpringK] * ext * a.arm_m / b.arm_m * p[kHingeR0] : 0.0;
    EXPECT_NEAR(c.torque_Nm[i], tau, 1e-5 * std::max(1.0, tau)) << radToDeg(thetas[i]);
    EXPECT_NEAR(c.energy_J[i], ext > 0.0 ? 0.5 * p[kSpringK] * ext * ext : 0.0, 1e-6);
  }
}

// Published behaviour (seed 000, SPEC 4.1) with the shipped geometry. The fit cannot reach all
// four facts (see the preset's description); these bounds are the "about" of the paper's text:
// 1 N m +- 0.5 at 0 deg, peak 10 +- 0.5 N m, PATA in the 90-120 deg band the text names as "large
// assistive torque", zero from 145 +- 5 deg.
TEST(SpringCam, ShippedGeometryReproducesThePublishedCurve) {
  const auto f = evaluateSpringCamFeatures(makeMechanism("spring_cam")->defaults());
  EXPECT_NEAR(f.torque_at_0_Nm, 1.0, 0.5);
  EXPECT_NEAR(f.peak_Nm, 10.0, 0.5);
  EXPECT_GE(f.pata_deg, 90.0);
  EXPECT_LE(f.pata_deg, 120.0);
  EXPECT_NEAR(f.zero_from_deg, 145.0, 5.0);
  EXPECT_NEAR(f.rms_residual, 0.80, 0.01);  // the figure quoted in the preset description
}

// The preset is a converged optimum of the fitter: refitting from it does not improve it.
TEST(SpringCam, ShippedGeometryIsAFittedOptimum) {
  const ParamValues p = makeMechanism("spring_cam")->defaults();
  const auto f = fitSpringCamToPublished(p);
  EXPECT_EQ(f.status, LsqStatus::Converged);
  EXPECT_GT(f.rms_residual, 0.80 - 0.005);
  EXPECT_EQ(p[kSpringK], f.params[kSpringK]);  // k is never changed
  EXPECT_EQ(p[kHingeR0], f.params[kHingeR0]);
}

TEST(SpringCam, AboveTheInitialHingeAngleTheTorqueIsZero) {
  const auto mech = makeMechanism("spring_cam");
  const ParamValues p = mech->defaults();
  const Curve c = mech->calcCurve(p, {p[kAlpha0], p[kAlpha0] + 0.1, kPi});
  ASSERT_TRUE(c.valid());
  for (double t : c.torque_Nm) EXPECT_EQ(t, 0.0);
  for (double e : c.energy_J) EXPECT_EQ(e, 0.0);
}

TEST(SpringCam, OverlappingRollerIsInvalidWithTheConditionAndTheAngle) {
  const auto mech = makeMechanism("spring_cam");
  ParamValues p = mech->defaults();
  p[kRollerR3] = 0.020;
  const Curve c = mech->calcCurve(p, {0.0, 1.0});
  EXPECT_FALSE(c.valid());
  EXPECT_TRUE(c.torque_Nm.empty());
  EXPECT_NE(c.invalid_reason.find("negative square root"), std::string::npos) << c.invalid_reason;
  EXPECT_NE(c.invalid_reason.find("theta = "), std::string::npos);
  EXPECT_EQ(mech->findParamsProblem(p), c.invalid_reason);
}

TEST(SpringCam, CamThatCannotPayOutEnoughCableIsInvalid) {
  const auto mech = makeMechanism("spring_cam");
  ParamValues p = mech->defaults();
  p[kHingeR0] = 0.050;  // twice the cable travel needed for the same hinge rotation
  const std::string why = mech->findParamsProblem(p);
  EXPECT_FALSE(why.empty());
  EXPECT_NE(why.find("theta = "), std::string::npos) << why;
}

TEST(SpringCam, OutOfRangeValuesAndAnglesAreReportedNotNaN) {
  const auto mech = makeMechanism("spring_cam");
  ParamValues p = mech->defaults();
  p[kCamR] = std::nan("");
  const Curve c = mech->calcCurve(p, {0.5});
  EXPECT_FALSE(c.valid());
  EXPECT_NE(c.invalid_reason.find("(r)"), std::string::npos) << c.invalid_reason;
  const Curve d = mech->calcCurve(mech->defaults(), {4.0});
  EXPECT_NE(d.invalid_reason.find("outside"), std::string::npos);
  EXPECT_FALSE(mech->calcCurve(ParamValues{1.0}, {0.5}).valid());
}

TEST(SpringCam, BothVariantsAreInTheFactoryAndShareTheMetadata) {
  const auto a = makeMechanism("spring_cam"), b = makeMechanism("spring_cam_paper");
  EXPECT_TRUE(a->isEnergyConsistent());
  EXPECT_FALSE(b->isEnergyConsistent());
  EXPECT_EQ(&a->params(), &b->params());
  EXPECT_EQ(a->indexOf("alpha_0"), kAlpha0);
  EXPECT_THROW(a->indexOf("nope"), InputError);
  EXPECT_THROW(makeMechanism("cam"), InputError);
  EXPECT_DOUBLE_EQ(a->defaults()[kSpringK], 13500.0);  // the paper's 13.5 N/mm
  EXPECT_DOUBLE_EQ(a->defaults()[kHingeR0], 0.025);
}
