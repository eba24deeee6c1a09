// E(theta) = integral of tau over theta (virtual work), for every mechanism in the factory.
// For each: E(theta_a) - E(theta_b) = integral from theta_a to theta_b of tau, trapezoid rule on
// a 0.05 deg grid (error ~ h^2/12 tau'' ~ 1e-7 relative, except at the spring's onset kink where
// it is O(h^2) in a single interval), required within 1 % (SPEC 4 / issue 3).

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/units.hpp"
#include "exo/torque/mechanism.hpp"

using namespace exo;
using namespace exo::torque;

namespace {
double worstEnergyMismatch(const Mechanism& m, const ParamValues& p) {
  std::vector<double> grid;
  for (int i = 0; i <= 3600; ++i) grid.push_back(kPi * i / 3600.0);
  const Curve c = m.calcCurve(p, grid);
  EXPECT_TRUE(c.valid()) << c.invalid_reason;
  if (!c.valid()) return 1.0;
  // Integral from theta to pi, accumulated from the top.
  std::vector<double> integral(grid.size(), 0.0);
  for (std::size_t i = grid.size() - 1; i-- > 0;)
    integral[i] =
        integral[i + 1] + 0.5 * (c.torque_Nm[i] + c.torque_Nm[i + 1]) * (grid[i + 1] - grid[i]);
  const double scale = std::max(integral.front(), 1e-9);
  double worst = 0.0;
  for (std::size_t i = 0; i < grid.size(); ++i)
    worst = std::max(worst, std::abs((c.energy_J[i] - c.energy_J.back()) - integral[i]) / scale);
  return worst;
}
}  // namespace

TEST(Energy, StoredEnergyEqualsTheIntegralOfTorqueForEveryMechanism) {
  for (const auto& id : mechanismIds()) {
    const auto m = makeMechanism(id);
    const double worst = worstEnergyMismatch(*m, m->defaults());
    if (m->isEnergyConsistent()) {
      EXPECT_LT(worst, 0.01) << id;
      EXPECT_LT(worst, 1e-4) << id << " (the exact models conserve energy far better than 1 %)";
    } else {
      // The literal appendix variant is kept to show the inconsistency SPEC 4.1 describes.
      EXPECT_GT(worst, 0.003) << id;
    }
  }
}

TEST(Energy, HoldsAcrossPerturbedSpringCamGeometries) {
  const auto m = makeMechanism("spring_cam");
  for (const auto& [key, factor] : std::vector<std::pair<std::string, double>>{
           {"r", 1.1}, {"w", 0.95}, {"l0", 0.8}, {"alpha_0", 1.05}, {"k", 0.7}}) {
    ParamValues p = m->defaults();
    p[m->indexOf(key)] *= factor;
    ASSERT_EQ(m->findParamsProblem(p), "") << key;
    EXPECT_LT(worstEnergyMismatch(*m, p), 1e-4) << key;
  }
}
