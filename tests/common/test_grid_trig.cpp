// The step table of uniform angle grids (grid_trig.hpp, issue 11, D-BENCH-3).
#include "exo/common/grid_trig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "exo/common/units.hpp"

using namespace exo;

TEST(GridTrig, TableEqualsTheLibrarySineAndCosineToRounding) {
  for (double h : {degToRad(0.1), degToRad(1.0), kPi / 1800.0, 1e-4}) {
    const TrigSteps& t = getTrigSteps(h);
    ASSERT_EQ(t.step_rad, h);
    for (std::size_t k = 0; k < kTrigBlock; ++k) {
      const double a = static_cast<double>(k) * h;
      EXPECT_EQ(t.kh[k], a);
      // A few ulp: each entry adds two rounded angles where std::cos rounds k h once.
      EXPECT_NEAR(t.cos_kh[k], std::cos(a), 1e-15) << k;
      EXPECT_NEAR(t.sin_kh[k], std::sin(a), 1e-15) << k;
    }
  }
}

TEST(GridTrig, ABlockIsOnItsStepsOnlyWhenEverySampleIs) {
  const double h = degToRad(0.1);
  const TrigSteps& t = getTrigSteps(h);
  std::vector<double> g;
  for (std::size_t i = 0; i < kTrigBlock; ++i) g.push_back(1.0 + static_cast<double>(i) * h);
  EXPECT_TRUE(isBlockOnSteps(g.data(), g.size(), t));
  EXPECT_TRUE(isBlockOnSteps(g.data() + 10, 100, t));  // any start inside a uniform grid
  std::vector<double> off = g;
  off[77] += 2e-15;  // beyond kOnStepRad
  EXPECT_FALSE(isBlockOnSteps(off.data(), off.size(), t));
  off = g;
  off[200] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(isBlockOnSteps(off.data(), off.size(), t));
  off = g;
  off[3] -= 1.0;
  EXPECT_FALSE(isBlockOnSteps(off.data(), off.size(), t));
  std::vector<double> longer(kTrigBlock + 1, 0.0);
  EXPECT_FALSE(isBlockOnSteps(longer.data(), longer.size(), getTrigSteps(0.0)));
}

TEST(GridTrig, AGridStepNeedsEnoughSamplesAndAPositiveStep) {
  std::vector<double> g;
  for (int i = 0; i < 20; ++i) g.push_back(0.01 * i);
  EXPECT_EQ(findGridStep(g), g[1] - g[0]);
  EXPECT_EQ(findGridStep({0.0, 0.1, 0.2}), 0.0);  // below 16 samples: evaluated directly
  std::vector<double> down(g.rbegin(), g.rend());
  EXPECT_EQ(findGridStep(down), 0.0);
}
