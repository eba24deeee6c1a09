// Two PATA definitions, one per purpose, and the test that they agree:
//   * torque::calcPeak (metrics.hpp): 0.5 deg grid, refined on 0.025 deg, then a parabola;
//     smooth in the parameters, so sensitivities can difference it. The studio's summary, its
//     plot marker and `curve` show it.
//   * torque::calcPata (pulley_beta.hpp): the parabola through the best three samples of a
//     0.1 deg curve (findCurvePeak); the beta solver and the exported level table use it.
// Both fit a parabola to a smooth peak; the error of a 3-point parabola is O(h^2 tau''' /
// tau''). Measured (2026-12-15): at most 5e-6 deg for the rope generators over the rail and
// the levels, 9e-5 deg for the spring-cam (a sharper peak), far inside the 0.1 deg shown.

#include <gtest/gtest.h>

#include <algorithm>

#include "exo/common/asset_dir.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/preset.hpp"
#include "exo/torque/pulley_beta.hpp"

using namespace exo;
using namespace exo::torque;

namespace {
// Stated tolerance: 1e-3 deg, a hundredth of the 0.1 deg the views print and 10x the worst
// difference measured.
constexpr double kAgreeDeg = 1e-3;

double worstDifferenceDeg(const std::string& preset_name, const std::string& key,
                          const std::vector<double>& values) {
  const Preset preset = findPreset(preset_name, assetSearchPath(EXOSTUDIO_ASSET_DIR));
  const auto mech = makeMechanism(preset.mechanism);
  double worst = 0.0;
  for (double v : values) {
    const ParamValues p = key.empty() ? preset.params : setParam(*mech, preset.params, key, v);
    const auto peak = calcPeak(*mech, p);
    EXPECT_TRUE(peak);
    worst = std::max(worst, std::abs(radToDeg(peak->angle_rad - calcPata(*mech, p))));
  }
  return worst;
}
}  // namespace

TEST(PataDefinitions, AgreeForThePulleyOverTheWholeRail) {
  std::vector<double> betas;
  for (int d = -30; d <= 30; d += 5) betas.push_back(degToRad(d));
  EXPECT_LT(worstDifferenceDeg("pulley_hit_pose", "beta", betas), kAgreeDeg);
}

TEST(PataDefinitions, AgreeForEveryMotorisedLevel) {
  EXPECT_LT(worstDifferenceDeg("motorised_hit_sase", "level", {1.0, 2.0, 3.0}), kAgreeDeg);
  std::vector<double> betas;
  for (int d = -30; d <= 30; d += 10) betas.push_back(degToRad(d));
  EXPECT_LT(worstDifferenceDeg("motorised_hit_sase", "beta", betas), kAgreeDeg);
}

TEST(PataDefinitions, AgreeForTheSpringCam) {
  EXPECT_LT(worstDifferenceDeg("spring_cam", "", {0.0}), kAgreeDeg);
}
