// The ROM map: layout, agreement with the one-pose check, the envelope, symmetry, reuse.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/rom_map.hpp"

using namespace exo;
using namespace exo::rom;

TEST(RomMap, DefaultGridIs181By181OverThetaHAndThetaS) {
  const RomMap m = calcRomMap(RomDesign{}, ExoJointLimits{}, RomGrid{});
  ASSERT_EQ(m.h_rad.size(), 181u);
  ASSERT_EQ(m.s_rad.size(), 181u);
  EXPECT_EQ(m.cells.size(), 181u * 181u);
  EXPECT_NEAR(m.h_rad.front(), degToRad(-90), 1e-15);
  EXPECT_NEAR(m.h_rad.back(), degToRad(90), 1e-12);
  EXPECT_NEAR(m.s_rad.back(), kPi, 1e-12);
  EXPECT_EQ(makeRomGrid(degToRad(0.5)).countS(), 361);
  EXPECT_EQ(makeRomGrid(degToRad(7.0)).countS(), 26);  // 0..175 deg: the grid never overshoots
}

TEST(RomMap, EveryCellIsTheOnePoseCheck) {
  RomDesign d;
  d.db_m = 0.02;
  d.phi_rad = degToRad(8.0);
  const ExoJointLimits l{degToRad(-70), degToRad(80), degToRad(-30), degToRad(165)};
  const RomMap m = calcRomMap(d, l, makeRomGrid(degToRad(2.0)));
  int blocked = 0;
  for (int ih = 0; ih < static_cast<int>(m.h_rad.size()); ++ih)
    for (int is = 0; is < static_cast<int>(m.s_rad.size()); ++is) {
      const PoseCheck p = checkWearerPose(
          d, l, {m.h_rad[static_cast<std::size_t>(ih)], m.s_rad[static_cast<std::size_t>(is)]});
      const std::size_t c = m.index(ih, is);
      ASSERT_EQ(m.cells[c], p.cell) << ih << " " << is;
      EXPECT_DOUBLE_EQ(m.exo_h_rad[c], p.exo.h_rad);
      EXPECT_DOUBLE_EQ(m.exo_s_rad[c], p.exo.s_rad);
      EXPECT_DOUBLE_EQ(m.slip_m[c], p.slip_m);
      blocked += p.cell != RomCell::Free;
    }
  EXPECT_GT(blocked, 0);  // the limits above do bite somewhere
}

TEST(RomMap, EnvelopeIsTheTopOfTheFreeRunFromTheLowestFreePose) {
  const RomMap m = calcRomMap(RomDesign{}, ExoJointLimits{}, RomGrid{});
  const int ns = static_cast<int>(m.s_rad.size());
  for (int ih = 0; ih < static_cast<int>(m.h_rad.size()); ++ih) {
    int is = 0;
    while (is < ns && m.at(ih, is) != RomCell::Free) ++is;
    ASSERT_LT(is, ns);
    while (is + 1 < ns && m.at(ih, is + 1) == RomCell::Free) ++is;
    EXPECT_EQ(m.envelope_valid[static_cast<std::size_t>(ih)], 1);
    EXPECT_DOUBLE_EQ(m.envelope_s_rad[static_cast<std::size_t>(ih)],
                     m.s_rad[static_cast<std::size_t>(is)]);
  }
}

TEST(RomMap, EnvelopePeaksInTheSagittalPlaneAndAgreesWithTheRange) {
  // Seed 001: "When theta_h,user = 0, the maximum value of theta_s,user is obtained."
  const RomDesign d;
  const RomMap m = calcRomMap(d, ExoJointLimits{}, RomGrid{});
  const RomRanges r = calcRomRanges(d, ExoJointLimits{});
  double best = 0.0;
  for (double e : m.envelope_s_rad) best = std::max(best, e);
  EXPECT_DOUBLE_EQ(m.envelope_s_rad[90], best);  // theta_h = 0 is column 90
  // The grid value is the range end rounded down to the 1 deg grid.
  EXPECT_NEAR(m.envelope_s_rad[90], std::floor(radToDeg(r.sagittal_max.angle_rad)) * kPi / 180,
              1e-12);
}

TEST(RomMap, MirrorSymmetricInThetaHForSymmetricStops) {
  // The design is symmetric about the sagittal plane (x0 -> -x0); with symmetric horizontal
  // stops the map is too.
  const RomMap m = calcRomMap(RomDesign{}, ExoJointLimits{}, RomGrid{});
  const int nh = static_cast<int>(m.h_rad.size()), ns = static_cast<int>(m.s_rad.size());
  for (int ih = 0; ih < nh; ++ih)
    for (int is = 0; is < ns; ++is)
      ASSERT_EQ(m.at(ih, is), m.at(nh - 1 - ih, is)) << ih << " " << is;
}

TEST(RomMap, RecomputingIntoTheSameMapDoesNotReallocate) {
  RomMap m;
  calcRomMapInto(RomDesign{}, ExoJointLimits{}, RomGrid{}, m);
  const void* cells = m.cells.data();
  const void* slip = m.slip_m.data();
  RomDesign d;
  d.phi_rad = degToRad(5.0);
  calcRomMapInto(d, ExoJointLimits{}, RomGrid{}, m);
  EXPECT_EQ(m.cells.data(), cells);
  EXPECT_EQ(m.slip_m.data(), slip);
  EXPECT_EQ(m.cells, calcRomMap(d, ExoJointLimits{}, RomGrid{}).cells);
}

TEST(RomMap, BadInputIsRejectedWithTheField) {
  try {
    makeRomGrid(0.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "step_deg");
  }
  RomGrid g;
  g.step_rad = std::nan("");
  EXPECT_THROW(calcRomMap(RomDesign{}, ExoJointLimits{}, g), InputError);
  RomDesign d;
  d.dexo_m = -0.1;
  try {
    calcRomMap(d, ExoJointLimits{}, RomGrid{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "dexo_m");
  }
}

TEST(RomMap, NoNanAnywhereOverRandomDesigns) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> phi(0.0, degToRad(30.0)), dv(0.05, 0.12), db(-0.02, 0.04),
      dist(0.08, 0.30);
  for (int i = 0; i < 20; ++i) {
    RomDesign d;
    d.phi_rad = phi(rng);
    d.dv_m = dv(rng);
    d.db_m = db(rng);
    d.duser_m = dist(rng);
    d.dexo_m = dist(rng);
    const RomMap m = calcRomMap(d, ExoJointLimits{}, makeRomGrid(degToRad(3.0)));
    for (std::size_t c = 0; c < m.cells.size(); ++c) {
      ASSERT_TRUE(std::isfinite(m.exo_h_rad[c]) && std::isfinite(m.exo_s_rad[c]) &&
                  std::isfinite(m.slip_m[c]));
    }
    const RomRanges r = calcRomRanges(d, ExoJointLimits{});
    EXPECT_TRUE(std::isfinite(r.sagittal_max.angle_rad) && std::isfinite(r.horizontalRange()));
  }
}

// Issue 11: the ROM view's "Map step" and the CLI's --step-deg take their range from one
// metadata, which is what makeRomGrid accepts; a fine map reports progress and can be cancelled.
TEST(RomMap, StepMetadataIsTheGridsRange) {
  const ParamMeta& m = romMapStepParam();
  EXPECT_DOUBLE_EQ(m.default_value, RomGrid{}.step_rad);
  EXPECT_NO_THROW(makeRomGrid(m.min_value));
  EXPECT_NO_THROW(makeRomGrid(m.max_value));
  EXPECT_THROW(makeRomGrid(m.min_value * (1.0 - 1e-9)), InputError);
  EXPECT_THROW(makeRomGrid(m.max_value * (1.0 + 1e-9)), InputError);
}

TEST(RomMap, ProgressReachesOneAndCancelStopsTheMap) {
  std::atomic<double> fraction{0.0};
  std::atomic<bool> cancel{false};
  const RomGrid fine = makeRomGrid(degToRad(0.25));  // 721 x 721
  const RomMap m = calcRomMap(RomDesign{}, ExoJointLimits{}, fine, Progress(&fraction, &cancel));
  EXPECT_EQ(m.cells.size(), 721u * 721u);
  EXPECT_DOUBLE_EQ(fraction.load(), 1.0);
  // Every fourth pose of the fine map is the 1 deg map's pose: the same check.
  const RomMap coarse = calcRomMap(RomDesign{}, ExoJointLimits{}, RomGrid{});
  for (int ih = 0; ih < 181; ih += 9)
    for (int is = 0; is < 181; is += 3)
      ASSERT_EQ(m.cells[m.index(4 * ih, 4 * is)], coarse.cells[coarse.index(ih, is)]);
  cancel = true;
  EXPECT_THROW(calcRomMap(RomDesign{}, ExoJointLimits{}, fine, Progress(&fraction, &cancel)),
               Cancelled);
  EXPECT_DOUBLE_EQ(fraction.load(), 1.0 / 721.0);  // after the first column
}
