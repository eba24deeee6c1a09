// Marker geometry without images: axes, rectification and the per-frame measurement from
// exactly known quadrilaterals.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/units.hpp"
#include "exo/imaging/frame_measurement.hpp"

using namespace exo;
using namespace exo::imaging;

namespace {
// A marker of side `side` px centred at c, its y axis turned `angle` forward (facing right).
MarkerQuad square(int id, Vec2 c, double angle, double side = 50.0) {
  const Vec2 d{std::sin(angle), std::cos(angle)}, e{d.y, -d.x};
  const double h = side / 2.0, sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  MarkerQuad q;
  q.id = id;
  for (std::size_t k = 0; k < 4; ++k)
    q.corners[k] = {c.x + h * (sx[k] * e.x + sy[k] * d.x), c.y + h * (sx[k] * e.y + sy[k] * d.y)};
  return q;
}
MarkerQuad mapped(MarkerQuad q, const Mat2& m, Vec2 about) {
  for (auto& p : q.corners) {
    const Vec2 v = m.apply({p.x - about.x, p.y - about.y});
    p = {about.x + v.x, about.y + v.y};
  }
  return q;
}
}  // namespace

TEST(FrameMeasurement, AxisOfAnUprightMarkerPointsDown) {
  const Vec2 a = calcMarkerAxis(square(0, {100, 100}, 0.0));
  EXPECT_NEAR(a.x, 0.0, 1e-12);
  EXPECT_NEAR(a.y, 1.0, 1e-12);
}

TEST(FrameMeasurement, RectificationUndoesACommonShearAndStretch) {
  // A linear camera distortion J applied to all markers: the measured angles must be those
  // before J (exact to rounding, since J is the same at every marker).
  const Mat2 J{1.25, 0.35, -0.05, 0.85};
  const MarkerSetup setup;
  const double sh = degToRad(70.0), el = degToRad(40.0);
  const std::vector<MarkerQuad> quads = {
      mapped(square(0, {300, 600}, 0.0), J, {400, 400}),
      mapped(square(1, {500, 380}, sh), J, {400, 400}),
      mapped(square(2, {650, 250}, sh + el, 40.0), J, {400, 400})};
  const FrameMeasurement raw = measureFromQuads(quads, setup, false);
  const FrameMeasurement fixed = measureFromQuads(quads, setup, true);
  ASSERT_TRUE(raw.complete() && fixed.complete());
  EXPECT_GT(std::abs(*raw.shoulder_rad - sh), degToRad(0.5));  // J does distort image angles
  EXPECT_NEAR(*fixed.shoulder_rad, sh, 1e-9);
  EXPECT_NEAR(*fixed.elbow_rad, el, 1e-9);
}

TEST(FrameMeasurement, AnglesFollowTheSegmentsWhereverTheMarkersSit) {
  const MarkerSetup setup;
  const double sh = degToRad(130.0), el = degToRad(75.0), lean = degToRad(12.0);
  const std::vector<MarkerQuad> quads = {
      square(0, {200, 700}, lean), square(2, {900, 90}, lean + sh + el),
      square(1, {600, 300}, lean + sh), square(9, {50, 50}, 0.3)};
  const FrameMeasurement f = measureFromQuads(quads, setup);
  ASSERT_TRUE(f.complete());
  EXPECT_NEAR(*f.shoulder_rad, sh, 1e-12);  // relative to the leaning trunk
  EXPECT_NEAR(*f.elbow_rad, el, 1e-12);
  EXPECT_EQ(f.other_ids, std::vector<int>{9});
  EXPECT_TRUE(f.missing().empty());
  EXPECT_TRUE(describeMissing(f, setup).empty());
}

TEST(FrameMeasurement, AMissingMarkerIsNamedAndOnlyItsAnglesAreEmpty) {
  const MarkerSetup setup;
  const FrameMeasurement f =
      measureFromQuads({square(0, {200, 700}, 0.0), square(1, {600, 300}, 1.0)}, setup);
  ASSERT_TRUE(f.shoulder_rad.has_value());
  EXPECT_NEAR(*f.shoulder_rad, 1.0, 1e-12);
  EXPECT_FALSE(f.elbow_rad.has_value());
  ASSERT_EQ(f.missing().size(), 1u);
  EXPECT_EQ(f.missing()[0], MarkedSegment::Forearm);
  EXPECT_EQ(describeMissing(f, setup),
            "forearm marker (DICT_4X4_50 id 2) not found; found: trunk (id 0), upper arm (id 1)");
  const FrameMeasurement none = measureFromQuads({}, setup);
  EXPECT_FALSE(none.shoulder_rad || none.elbow_rad);
  EXPECT_NE(describeMissing(none, setup).find("found: no marker of the setup"), std::string::npos);
}

TEST(FrameMeasurement, AMirroredQuadIsNotUsed) {
  MarkerQuad q = square(1, {600, 300}, 0.5);
  std::swap(q.corners[1], q.corners[3]);  // counter-clockwise: seen from behind / mirrored
  const FrameMeasurement f = measureFromQuads({square(0, {200, 700}, 0.0), q}, MarkerSetup{});
  EXPECT_FALSE(f.markers[1].has_value());
  EXPECT_FALSE(f.shoulder_rad.has_value());
}
