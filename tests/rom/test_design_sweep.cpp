// Seed 001's design facts on the model: the ROM grows with phi and d_v, d_b helps up to a
// point, and the chosen design covers the ROM measured with the device.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "exo/common/units.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/reference.hpp"
#include "exo/rom/rom_map.hpp"

using namespace exo;
using namespace exo::rom;

namespace {

struct Rom {
  double sagittal_deg;
  double free_fraction;
  double max_slip_m;
};

Rom calcRom(const RomDesign& d) {
  const ExoJointLimits l;
  const RomRanges r = calcRomRanges(d, l);
  const RomMap m = calcRomMap(d, l, RomGrid{});
  return {radToDeg(r.sagittal_max.angle_rad), m.free_fraction, m.max_abs_slip_free_m};
}

}  // namespace

TEST(DesignSweep, RomGrowsWithPhi) {
  // Over seed 001's range (up to its chosen 15 deg) and on to 20 deg, where the arm clears the
  // joint, both the sagittal maximum and the free area grow strictly. Beyond it the sagittal
  // maximum stays on the sagittal stop and the area levels off: the tilted axis makes the
  // sagittal stop bite a little more off the sagittal plane (0.9405 at 20 deg, 0.9382 at 30 deg).
  Rom prev{0, 0, 0};
  double peak_area = 0.0;
  for (double deg = 0.0; deg <= 30.0; deg += 5.0) {
    RomDesign d;
    d.phi_rad = degToRad(deg);
    const Rom r = calcRom(d);
    EXPECT_GE(r.sagittal_deg, prev.sagittal_deg - 1e-9) << deg;
    if (deg > 0.0 && deg <= 20.0) {
      EXPECT_GT(r.sagittal_deg, prev.sagittal_deg + 4.0) << deg;  // about 5 deg per 5 deg
      EXPECT_GT(r.free_fraction, prev.free_fraction + 0.01) << deg;
    }
    if (deg > 20.0) {
      EXPECT_GT(r.free_fraction, peak_area - 0.005) << deg;  // plateau
    }
    peak_area = std::max(peak_area, r.free_fraction);
    prev = r;
  }
}

TEST(DesignSweep, RomGrowsWithDv) {
  Rom prev{0, 0, 0};
  for (double mm = 50.0; mm <= 120.0; mm += 10.0) {
    RomDesign d;
    d.dv_m = mm * 1e-3;
    const Rom r = calcRom(d);
    EXPECT_GE(r.sagittal_deg, prev.sagittal_deg - 1e-9) << mm;
    EXPECT_GE(r.free_fraction, prev.free_fraction) << mm;
    if (mm <= 90.0 && mm > 50.0) {
      EXPECT_GT(r.sagittal_deg, prev.sagittal_deg + 2.0) << mm;
    }
    prev = r;
  }
}

TEST(DesignSweep, DbHelpsUpToAPoint) {
  // A posterior CSE enlarges the ROM, but each further 10 mm gains less (the sagittal stop
  // takes over from the arm clearance near 20 mm) and the map saturates, while the sleeve's
  // slide along the arm, our measure of the discomfort seed 001 names, grows as d_b itself.
  std::vector<Rom> rs;
  for (double mm : {0.0, 10.0, 20.0, 30.0, 40.0}) {
    RomDesign d;
    d.db_m = mm * 1e-3;
    rs.push_back(calcRom(d));
    EXPECT_NEAR(rs.back().max_slip_m, d.db_m, 1e-4) << mm;  // |slip| up to d_b (0.1 mm: grid)
  }
  for (std::size_t i = 1; i < rs.size(); ++i) {
    EXPECT_GT(rs[i].sagittal_deg, rs[i - 1].sagittal_deg);
    EXPECT_GE(rs[i].free_fraction, rs[i - 1].free_fraction);
  }
  for (std::size_t i = 2; i < rs.size(); ++i) {
    EXPECT_LT(rs[i].sagittal_deg - rs[i - 1].sagittal_deg,
              rs[i - 1].sagittal_deg - rs[i - 2].sagittal_deg);
  }
  EXPECT_GT(rs[1].sagittal_deg - rs[0].sagittal_deg,
            2.0 * (rs[4].sagittal_deg - rs[3].sagittal_deg));
  EXPECT_DOUBLE_EQ(rs[3].free_fraction, 1.0);  // every pose of the grid is free from 30 mm on
  RomDesign front;
  front.db_m = -0.01;
  EXPECT_LT(calcRom(front).sagittal_deg, rs[0].sagittal_deg);  // a CSE in front hurts
}

TEST(DesignSweep, ChosenDesignCoversTheRomMeasuredWithTheDevice) {
  // phi 15 deg, d_v 80 mm, d_b 10 mm (seed 001) against table V with HIT-POSE: sagittal
  // 164.46 deg, horizontal 158.28 deg (taken as the full horizontal F/E span, D-ROM-7).
  const RomDesign d;
  ASSERT_DOUBLE_EQ(radToDeg(d.phi_rad), 15.0);
  ASSERT_DOUBLE_EQ(d.dv_m, 0.080);
  ASSERT_DOUBLE_EQ(d.db_m, 0.010);
  const RomRanges r = calcRomRanges(d, ExoJointLimits{});
  const auto& t = measuredRomHitPose();
  ASSERT_TRUE(r.valid);
  EXPECT_GE(r.sagittal_max.angle_rad, t.rows[0].with_rad);
  EXPECT_GE(r.horizontalRange(), t.rows[1].with_rad);
  // Pinned model figures (regression, 0.01 deg): sagittal 168.91 deg ended by the arm
  // clearance, horizontal -93.58..93.58 deg ended by the horizontal stops.
  EXPECT_NEAR(radToDeg(r.sagittal_max.angle_rad), 168.91, 0.01);
  EXPECT_EQ(r.sagittal_max.limited_by, RomCell::ArmHitsJoint);
  EXPECT_NEAR(radToDeg(r.horizontal_max.angle_rad), 93.58, 0.01);
  EXPECT_NEAR(radToDeg(r.horizontal_min.angle_rad), -93.58, 0.01);
  EXPECT_NEAR(radToDeg(r.sagittal_min.angle_rad), -47.42, 0.01);
}

TEST(DesignSweep, TheCoverageDependsOnTheArmClearance) {
  // The clearance is our estimate (D-ROM-5): with a 55 mm arm the chosen design would no
  // longer cover the measured 164.46 deg; this is the test that can fail.
  RomDesign d;
  d.arm_clearance_m = 0.055;
  const RomRanges r = calcRomRanges(d, ExoJointLimits{});
  EXPECT_LT(r.sagittal_max.angle_rad, measuredRomHitPose().rows[0].with_rad);
}
