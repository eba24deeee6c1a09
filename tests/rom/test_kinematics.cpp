// DH chains of SPEC section 5: the closed forms against the modified-DH product, the frames'
// physical meaning, and the inverse kinematics' round trips.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/rom/kinematics.hpp"

using namespace exo;
using namespace exo::rom;

namespace {

// Round-trip tolerance of the brief: 1e-9 m on positions of about 0.2 m (double rounding leaves
// about 1e-16 relative, so 1e-9 is loose and still catches any wrong branch or sign).
constexpr double kTolM = 1e-9;

RomDesign randomDesign(std::mt19937& rng) {
  std::uniform_real_distribution<double> phi(0.0, degToRad(30.0)), dv(0.05, 0.12), db(-0.02, 0.04),
      dist(0.08, 0.30);
  RomDesign d;
  d.phi_rad = phi(rng);
  d.dv_m = dv(rng);
  d.db_m = db(rng);
  d.duser_m = dist(rng);
  d.dexo_m = dist(rng);
  return d;
}

}  // namespace

TEST(Dh, TransformIsCraigsModifiedConvention) {
  const DhRow row{0.3, 0.05, 0.02, -0.7};
  const Eigen::Matrix4d t = dhTransform(row).matrix();
  const double ca = std::cos(0.3), sa = std::sin(0.3), ct = std::cos(-0.7), st = std::sin(-0.7);
  Eigen::Matrix4d expected;               // Craig (2005) eq. 3.6
  expected << ct, -st, 0, 0.05,           //
      st * ca, ct * ca, -sa, -sa * 0.02,  //
      st * sa, ct * sa, ca, ca * 0.02,    //
      0, 0, 0, 1;
  EXPECT_LT((t - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Kinematics, WearerTableIsTheSpecTable) {
  const auto rows = wearerDhRows(0.16, {0.2, 0.5});
  EXPECT_DOUBLE_EQ(rows[0].alpha_rad, 0.0);
  EXPECT_DOUBLE_EQ(rows[0].theta_rad, kPi / 2 + 0.2);
  EXPECT_DOUBLE_EQ(rows[1].alpha_rad, -kPi / 2);
  EXPECT_DOUBLE_EQ(rows[1].theta_rad, -kPi / 2 + 0.5);
  EXPECT_DOUBLE_EQ(rows[2].a_m, 0.16);
}

TEST(Kinematics, ExoTableIsTheSpecTableWithJointThreeOnThetaHExo) {
  RomDesign d;
  const auto lit = exoDhRows(d, {0.2, 0.5}, PitchSign::PaperLiteral);
  EXPECT_DOUBLE_EQ(lit[0].alpha_rad, kPi / 2);
  EXPECT_DOUBLE_EQ(lit[0].d_m, d.db_m);
  EXPECT_DOUBLE_EQ(lit[1].alpha_rad, -kPi / 2 + d.phi_rad);
  EXPECT_DOUBLE_EQ(lit[1].d_m, d.dv_m);
  EXPECT_DOUBLE_EQ(lit[2].theta_rad, kPi / 2 + 0.2);  // theta_h,exo (the paper prints th_h,user)
  EXPECT_DOUBLE_EQ(lit[3].d_m, -d.dv_m);
  EXPECT_DOUBLE_EQ(lit[4].alpha_rad, -kPi / 2);
  EXPECT_DOUBLE_EQ(lit[4].theta_rad, -d.phi_rad - kPi / 2 + 0.5);
  EXPECT_DOUBLE_EQ(lit[5].a_m, d.dexo_m);
  const auto con = exoDhRows(d, {0.2, 0.5});
  EXPECT_DOUBLE_EQ(con[1].alpha_rad, -kPi / 2 - d.phi_rad);  // D-ROM-2
}

TEST(Kinematics, WearerClosedFormEqualsTheDhProduct) {
  std::mt19937 rng(20261212);
  std::uniform_real_distribution<double> h(-kPi, kPi), s(-0.5, kPi + 0.5), dist(0.08, 0.3);
  for (int i = 0; i < 500; ++i) {
    const ShoulderAngles a{h(rng), s(rng)};
    const double duser = dist(rng);
    const auto rows = wearerDhRows(duser, a);
    const Eigen::Vector3d p = calcChainPose(rows).translation();
    EXPECT_LT((p - calcWearerSleeve(duser, a)).norm(), 1e-15) << i;
  }
}

TEST(Kinematics, ExoClosedFormEqualsTheDhProduct) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> h(-kPi, kPi), s(-kPi, kPi);
  for (int i = 0; i < 500; ++i) {
    const RomDesign d = randomDesign(rng);
    const ShoulderAngles a{h(rng), s(rng)};
    const auto rows = exoDhRows(d, a);
    EXPECT_LT((calcChainPose(rows).translation() - calcExoSleeve(d, a)).norm(), 1e-15) << i;
  }
}

TEST(Kinematics, FramesMeanWhatTheSpecSays) {
  const double D = 0.2;
  // theta_s = 0 hangs the arm (+z0 down), pi/2 points it forward (+y0), theta_h = +pi/2 outward.
  EXPECT_LT((calcWearerSleeve(D, {0.0, 0.0}) - Eigen::Vector3d(0, 0, D)).norm(), 1e-15);
  EXPECT_LT((calcWearerSleeve(D, {0.0, kPi / 2}) - Eigen::Vector3d(0, D, 0)).norm(), 1e-15);
  EXPECT_LT((calcWearerSleeve(D, {kPi / 2, kPi / 2}) - Eigen::Vector3d(-D, 0, 0)).norm(), 1e-15);
  // Row 1 of table II puts the CSE d_b behind the CSU ("d_b shifts CSE posteriorly").
  RomDesign d;
  const auto rows = exoDhRows(d, {0.0, 0.0});
  const Eigen::Vector3d o1 = calcChainPose(std::span(rows).first(1)).translation();
  EXPECT_LT((o1 - getCse(d)).norm(), 1e-15);
  EXPECT_NEAR(o1.y(), -d.db_m, 1e-15);
  // The horizontal joint sits above the shoulder (z < 0), tilted backwards by phi.
  const Eigen::Vector3d j = calcHorizontalJointCentre(d);
  EXPECT_NEAR(j.z(), -d.dv_m * std::cos(d.phi_rad), 1e-15);
  EXPECT_NEAR(j.y(), -d.db_m - d.dv_m * std::sin(d.phi_rad), 1e-15);
}

TEST(Kinematics, SleeveDoesNotDependOnDvBecauseRowsTwoAndFourCancel) {
  // Why d_v enters the ROM only through the clearance check (D-ROM-5).
  RomDesign a, b;
  b.dv_m = 0.12;
  a.dv_m = 0.05;
  for (PitchSign sign : {PitchSign::Consistent, PitchSign::PaperLiteral}) {
    const auto ra = exoDhRows(a, {0.4, 1.9}, sign);
    const auto rb = exoDhRows(b, {0.4, 1.9}, sign);
    EXPECT_LT((calcChainPose(ra).translation() - calcChainPose(rb).translation()).norm(), 1e-15);
  }
}

TEST(Kinematics, ConsistentPitchMakesThetaSExoTheSagittalElevation) {
  // D-ROM-2: with the printed alpha_1 the sleeve's elevation from the CSE is theta_s,exo - 2 phi;
  // with the consistent sign joint 5's -phi offset cancels the tilt.
  RomDesign d;
  d.db_m = 0.0;
  for (double th : {0.3, 1.2, 2.5}) {
    const auto con = exoDhRows(d, {0.0, th});
    const auto lit = exoDhRows(d, {0.0, th}, PitchSign::PaperLiteral);
    EXPECT_NEAR(sagittalElevation(calcChainPose(con).translation()), th, 1e-12);
    EXPECT_NEAR(sagittalElevation(calcChainPose(lit).translation()), th - 2 * d.phi_rad, 1e-12);
  }
}

TEST(Kinematics, WearerFkOfIkIsTheInputOverARandomSample) {
  std::mt19937 rng(12345);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> dist(0.08, 0.3);
  for (int i = 0; i < 2000; ++i) {
    const double D = dist(rng);
    const Eigen::Vector3d p = D * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const ShoulderAngles a = solveWearerIk(p);
    EXPECT_GE(a.s_rad, 0.0);
    EXPECT_LE(a.s_rad, kPi);
    EXPECT_LT((calcWearerSleeve(D, a) - p).norm(), kTolM) << i;
  }
}

TEST(Kinematics, WearerFkOfIkAtTheEdges) {
  const double D = 0.16;
  const std::vector<ShoulderAngles> edges = {
      {0.0, 0.0},         {1.0, 0.0},          {0.0, kPi},       {-2.0, kPi},
      {kPi, kPi / 2},     {-kPi, kPi / 2},     {kPi / 2, 1e-12}, {0.0, kPi - 1e-12},
      {kPi / 2, kPi / 2}, {-kPi / 2, kPi / 2}, {3.0, 2.0}};
  for (const auto& e : edges) {
    const Eigen::Vector3d p = calcWearerSleeve(D, e);
    EXPECT_LT((calcWearerSleeve(D, solveWearerIk(p)) - p).norm(), kTolM)
        << e.h_rad << " " << e.s_rad;
  }
  // On the vertical the plane of elevation is undefined and reported as 0.
  EXPECT_DOUBLE_EQ(solveWearerIk({0, 0, D}).h_rad, 0.0);
  EXPECT_DOUBLE_EQ(solveWearerIk({0, 0, -D}).s_rad, kPi);
}

TEST(Kinematics, WearerIkOfFkRecoversTheAnglesInsideItsDomain) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> h(-kPi + 1e-6, kPi), s(1e-6, kPi - 1e-6);
  for (int i = 0; i < 1000; ++i) {
    const ShoulderAngles a{h(rng), s(rng)};
    const ShoulderAngles b = solveWearerIk(calcWearerSleeve(0.2, a));
    EXPECT_NEAR(b.h_rad, a.h_rad, 1e-9);
    EXPECT_NEAR(b.s_rad, a.s_rad, 1e-9);
  }
}

TEST(Kinematics, ExoFkOfIkIsTheInputOverARandomSampleAndAtTheEdges) {
  std::mt19937 rng(4242);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const RomDesign d = randomDesign(rng);
    const Eigen::Vector3d p =
        getCse(d) + d.dexo_m * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const ShoulderAngles a = solveExoIk(d, p);
    EXPECT_LE(std::abs(a.h_rad), kPi / 2 + 1e-15);
    EXPECT_LT((calcExoSleeve(d, a) - p).norm(), kTolM) << i;
  }
  RomDesign d;
  for (const auto& e : std::vector<ShoulderAngles>{{0.0, d.phi_rad},
                                                   {0.0, d.phi_rad + kPi},
                                                   {kPi / 2, 1.0},
                                                   {-kPi / 2, 1.0},
                                                   {0.0, 0.0},
                                                   {0.0, kPi},
                                                   {1.0, d.phi_rad - 1e-12}}) {
    const Eigen::Vector3d p = calcExoSleeve(d, e);
    EXPECT_LT((calcExoSleeve(d, solveExoIk(d, p)) - p).norm(), kTolM) << e.h_rad << " " << e.s_rad;
  }
}

TEST(Kinematics, IkRejectsTheCentreAndNonFinitePoints) {
  EXPECT_THROW(solveWearerIk({0, 0, 0}), InputError);
  EXPECT_THROW(solveWearerIk({std::nan(""), 0, 0.1}), InputError);
  RomDesign d;
  EXPECT_THROW(solveExoIk(d, getCse(d)), InputError);
  EXPECT_THROW(solveExoIk(d, {0, INFINITY, 0}), InputError);
}
