// ROM maximum and held task angle of a measured trace.

#include <gtest/gtest.h>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/imaging/trajectory.hpp"

using namespace exo;
using namespace exo::imaging;

TEST(Trajectory, ASingleOutlierFrameDoesNotSetTheMaximum) {
  AngleTrace t;
  for (int i = 0; i < 50; ++i) {
    t.time_s.push_back(i * 0.04);
    t.angle_rad.push_back(
        degToRad(i < 25 ? 4.0 * i : 196.0 - 4.0 * i));  // peak 96 deg at i = 24, 25
  }
  t.angle_rad[10] = degToRad(175.0);  // one mis-detected frame
  const TraceMaximum m = calcTraceMaximum(t);
  EXPECT_NEAR(radToDeg(m.angle_rad), 96.0, 1e-9);
  t.angle_rad.back() = degToRad(179.0);  // an outlier at the end cannot set it either
  EXPECT_NEAR(radToDeg(calcTraceMaximum(t).angle_rad), 96.0, 1e-9);
  EXPECT_THROW(calcTraceMaximum(AngleTrace{}), InputError);
  AngleTrace one{{0.0}, {0.5}};
  EXPECT_DOUBLE_EQ(calcTraceMaximum(one).angle_rad, 0.5);
}

TEST(Trajectory, HeldPostureIsTheSharedWindowRule) {
  AngleTrace t;
  for (int i = 0; i < 100; ++i) {  // 25 fps: moving for 2 s, then held at 80 deg
    t.time_s.push_back(i / 25.0);
    t.angle_rad.push_back(degToRad(i < 50 ? 2.0 * i : 80.0 + (i % 2)));
  }
  const auto h = findHeldPosture(t);
  ASSERT_TRUE(h.has_value());
  EXPECT_DOUBLE_EQ(h->start_s, 2.0);
  EXPECT_NEAR(radToDeg(h->mean_rad), 80.5, 0.05);
}
