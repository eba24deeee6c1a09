// Metrics over any mechanism: peak and PATA, zones, assist fraction and sensitivities, checked
// against analytic derivatives and against finite differences of a brute-force peak.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/torque/spring_cam.hpp"

using namespace exo;
using namespace exo::torque;

namespace {
// Peak by brute force on a 0.002 deg grid around the refined PATA.
Peak brutePeak(const Mechanism& m, const ParamValues& p, double around) {
  std::vector<double> g;
  for (int i = -1000; i <= 1000; ++i) g.push_back(around + degToRad(0.002) * i);
  const Curve c = m.calcCurve(p, g);
  std::size_t best = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (c.torque_Nm[i] > c.torque_Nm[best]) best = i;
  return {c.torque_Nm[best], g[best]};
}
}  // namespace

TEST(Metrics, RefinedPeakAgreesWithABruteForceSearch) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues p = m->defaults();
  const Peak pk = *calcPeak(*m, p);
  const Peak brute = brutePeak(*m, p, pk.angle_rad);
  // Brute grid 0.002 deg: its peak is within tau'' h^2/8 ~ 1e-9 N m of the true one, its angle
  // within 0.001 deg.
  EXPECT_NEAR(pk.torque_Nm, brute.torque_Nm, 1e-8);
  EXPECT_NEAR(radToDeg(pk.angle_rad), radToDeg(brute.angle_rad), 0.0011);
}

// tau is linear in k, so d peak / d k = peak / k and d PATA / d k = 0; alpha_0 shifts the curve
// sideways, so d PATA / d alpha_0 = 1 and d peak / d alpha_0 = 0 (the peak is interior).
TEST(Metrics, SensitivitiesMatchTheAnalyticDerivatives) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues p = m->defaults();
  const Peak pk = *calcPeak(*m, p);
  const auto s = calcSensitivities(*m, p);
  ASSERT_EQ(s.size(), p.size());
  EXPECT_NEAR(*s[kSpringK].dpeak_Nm, pk.torque_Nm / p[kSpringK], 1e-6 * pk.torque_Nm / p[kSpringK]);
  EXPECT_NEAR(*s[kSpringK].dpata_rad, 0.0, 1e-9);
  // The parabola-vertex PATA moves by ~1e-8 rad as the curve slides over the 0.025 deg grid;
  // over the central difference's 2h = 2.8e-4 rad that is up to ~1e-4.
  EXPECT_NEAR(*s[kAlpha0].dpata_rad, 1.0, 1e-4);
  EXPECT_NEAR(*s[kAlpha0].dpeak_Nm, 0.0, 1e-4);
  for (const auto& x : s) EXPECT_TRUE(x.central) << x.key;
}

// Every sensitivity against a finite difference of the brute-force peak with a 100x larger
// step (1e-2 of the range): O(h^2) truncation there is ~1e-4 relative for these smooth curves;
// tolerance 2 % of the value plus 2e-3 of the peak per range unit for the near-zero ones.
TEST(Metrics, SensitivitiesAgreeWithIndependentFiniteDifferences) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues p = m->defaults();
  const auto s = calcSensitivities(*m, p);
  const Peak base = *calcPeak(*m, p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& meta = m->params()[i];
    const double h = 1e-3 * (meta.max_value - meta.min_value);
    ParamValues up = p, dn = p;
    up[i] += h;
    dn[i] -= h;
    if (!m->findParamsProblem(up).empty() || !m->findParamsProblem(dn).empty()) continue;
    const Peak pu = brutePeak(*m, up, base.angle_rad), pd = brutePeak(*m, dn, base.angle_rad);
    const double dpeak = (pu.torque_Nm - pd.torque_Nm) / (2 * h);
    const double range = meta.max_value - meta.min_value;
    EXPECT_NEAR(*s[i].dpeak_Nm, dpeak, 0.02 * std::abs(dpeak) + 2e-3 * base.torque_Nm / range)
        << meta.key;
    const double dpata = (pu.angle_rad - pd.angle_rad) / (2 * h);
    // Brute angles are quantised to 0.002 deg: error <= 0.002 deg / (2h).
    EXPECT_NEAR(*s[i].dpata_rad, dpata, 0.02 * std::abs(dpata) + degToRad(0.002) / (2 * h))
        << meta.key;
  }
}

TEST(Metrics, ZonesOfTheSpringCamAreAssistThenZeroWithTheEdgeAtTheOnset) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues p = m->defaults();
  const Metrics mt = calcMetrics(*m, p);
  ASSERT_EQ(mt.zones.size(), 2u);
  EXPECT_EQ(mt.zones[0].kind, "assist");
  EXPECT_EQ(mt.zones[1].kind, "zero");
  EXPECT_DOUBLE_EQ(mt.zones[0].from_rad, 0.0);
  EXPECT_DOUBLE_EQ(mt.zones[1].to_rad, kPi);
  EXPECT_FALSE(mt.critical_rad.has_value());
  // Onset by an independent bisection on the torque: calcMetrics refines every zone edge by
  // bisection to 0.5 deg / 2^30, so the two agree to 1e-6 deg.
  double lo = 0.0, hi = kPi;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (m->calcCurve(p, {mid}).torque_Nm[0] > 0.0 ? lo : hi) = mid;
  }
  EXPECT_NEAR(radToDeg(mt.zones[1].from_rad), radToDeg(lo), 1e-6);
  EXPECT_GT(mt.max_energy_J, 0.0);
}

TEST(Metrics, ZonesSplitAtACriticalAngle) {
  Curve c;
  c.theta_rad = {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0};
  c.torque_Nm = {0.0, 1.0, 2.0, 3.0, 2.0, 0.0, 0.0};
  const auto z = findZones(c, 1.2);
  ASSERT_EQ(z.size(), 4u);
  EXPECT_EQ(z[0].kind, "zero");
  EXPECT_NEAR(z[0].to_rad, 0.0, 1e-12);  // linear from (0.5, 1) and (1, 2) reaches 0 at 0
  EXPECT_EQ(z[1].kind, "phase_I");
  EXPECT_DOUBLE_EQ(z[1].to_rad, 1.2);
  EXPECT_EQ(z[2].kind, "phase_II");
  EXPECT_NEAR(z[2].to_rad, 2.5,
              1e-12);  // line through (1.5, 3), (2, 2) reaches 0 at 3.0 -> clamped
  EXPECT_EQ(z[3].kind, "zero");
}

TEST(Metrics, AssistFractionIsTorqueOverLoadAndEmptyWhereTheLoadVanishes) {
  Curve c;
  c.theta_rad = {0.0, 1.0, 2.0};
  c.torque_Nm = {1.0, 4.0, 3.0};
  const auto f = calcAssistFraction(c, {0.0, 8.0, 6.0});
  EXPECT_FALSE(f[0].has_value());
  EXPECT_DOUBLE_EQ(*f[1], 0.5);
  EXPECT_DOUBLE_EQ(*f[2], 0.5);
}

TEST(Metrics, InvalidSetsThrowWithTheReason) {
  const auto m = makeMechanism("spring_cam");
  ParamValues p = m->defaults();
  p[kRollerR3] = 0.02;
  EXPECT_FALSE(calcPeak(*m, p).has_value());
  EXPECT_THROW(calcMetrics(*m, p), InputError);
  EXPECT_THROW(calcSensitivities(*m, p), InputError);
}
