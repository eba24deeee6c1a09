#include <gtest/gtest.h>

#include "exo/anthropometry/part_effect.hpp"
#include "exo/common/units.hpp"

using namespace exo;

TEST(PartEffect, SaysWhatEachPartAddsAt90DegAndAtTheTaskAngle) {  // issue 12
  const Wearer w = makeWearer({1.75, 70.0, Sex::Male, SegmentTableId::Winter2009});
  LoadCase load;  // task angle 120 deg
  load.device_masses = {{"cuff", 0.08, 0.14}, {"wrist strap", 0.05, 0.2, ArmSegment::kForearm}};
  const auto effects = calcPartEffects(w, load);
  ASSERT_EQ(effects.size(), 2u);
  // By hand: 0.08 x 9.81 x 0.14 = 0.110 N m at 90 deg; x sin 120 deg = 0.095 N m.
  EXPECT_NEAR(effects[0].at_90deg_Nm, 0.08 * kGravity * 0.14, 1e-12);
  EXPECT_NEAR(effects[0].at_task_Nm, 0.08 * kGravity * 0.14 * std::sin(degToRad(120.0)), 1e-12);
  EXPECT_EQ(describePartEffect(effects[0]),
            "cuff 0.08 kg: +0.11 N m at 90 deg, +0.10 N m at 120 deg");
  // The parts add up to the whole: the one load rule, part by part.
  LoadCase none = load;
  none.device_masses.clear();
  EXPECT_NEAR(effects[0].at_90deg_Nm + effects[1].at_90deg_Nm,
              calcLoadTorque(w, load, kPi / 2) - calcLoadTorque(w, none, kPi / 2), 1e-12);
  EXPECT_NEAR(effects[0].inertia_kgm2 + effects[1].inertia_kgm2,
              calcArmInertia(w, load) - calcArmInertia(w, none), 1e-12);
  load.task_angle_rad = kPi / 2;
  EXPECT_EQ(describePartEffect(calcPartEffects(w, load)[0]), "cuff 0.08 kg: +0.11 N m at 90 deg");
}
