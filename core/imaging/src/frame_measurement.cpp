// Joint angles of one frame from its marker quadrilaterals.
//
// A marker is a printed square stuck flat on its segment with its printed top-to-bottom
// direction (its y axis) pointing distally along the segment (D-IMAGING-1). In the image the
// square becomes a quadrilateral; its y axis is the direction from the top edge's midpoint to
// the bottom edge's midpoint, and its x axis turned a quarter turn points the same way, so the
// two are averaged to halve the corner noise.
//
// Camera tilt (D-IMAGING-3): when the camera is not square to the sagittal plane, the plane is
// seen through a map J (locally linear), and image angles are not plane angles. Every marker
// is a square, so its edge matrix M (columns: x edge, y edge) equals s J R (scale, rotation),
// and M M^T / |det M| = J J^T / |det J| whatever the marker's rotation. Averaging this over the
// markers and taking the inverse square root gives a map that undoes J up to a common rotation,
// which leaves the angles between segments unchanged. Depth differences between markers (the
// arm is nearer the camera than the trunk) change only the scale s, so they do not bias it.

#include "exo/imaging/frame_measurement.hpp"

#include <cmath>

#include "exo/common/units.hpp"

namespace exo::imaging {
namespace {
Vec2 mid(Vec2 p, Vec2 q) { return {(p.x + q.x) / 2.0, (p.y + q.y) / 2.0}; }
Vec2 sub(Vec2 p, Vec2 q) { return {p.x - q.x, p.y - q.y}; }
double norm(Vec2 v) { return std::hypot(v.x, v.y); }
Vec2 unit(Vec2 v) {
  const double n = norm(v);
  return n > 0.0 ? Vec2{v.x / n, v.y / n} : Vec2{0.0, 0.0};
}
// Edge vectors of the marker's own frame in the image: x (left to right), y (top to bottom).
Vec2 xEdge(const MarkerQuad& q) { return sub(mid(q.corners[1], q.corners[2]), mid(q.corners[0], q.corners[3])); }
Vec2 yEdge(const MarkerQuad& q) { return sub(mid(q.corners[3], q.corners[2]), mid(q.corners[0], q.corners[1])); }
double quadArea(const MarkerQuad& q) {
  double s = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec2 p = q.corners[i], r = q.corners[(i + 1) % 4];
    s += p.x * r.y - r.x * p.y;
  }
  return s / 2.0;  // > 0 for a marker seen from its printed side (clockwise on a y-down image)
}
}  // namespace

Vec2 calcMarkerAxis(const MarkerQuad& quad, const Mat2& rectify) {
  const Vec2 y = unit(rectify.apply(yEdge(quad)));
  const Vec2 x = unit(rectify.apply(xEdge(quad)));
  const Vec2 x_turned{-x.y, x.x};  // a quarter turn from +x toward +y: x becomes y
  return unit({y.x + x_turned.x, y.y + x_turned.y});
}

double calcMarkerSide(const MarkerQuad& quad) {
  double s = 0.0;
  for (std::size_t i = 0; i < 4; ++i) s += norm(sub(quad.corners[(i + 1) % 4], quad.corners[i]));
  return s / 4.0;
}

Mat2 calcRectification(const std::vector<MarkerQuad>& quads) {
  double n11 = 0.0, n12 = 0.0, n22 = 0.0;
  int used = 0;
  for (const auto& q : quads) {
    const Vec2 x = xEdge(q), y = yEdge(q);
    const double det = x.x * y.y - y.x * x.y;  // det of M = [x y]
    if (!(det > 1e-9 * (norm(x) * norm(y))) || !std::isfinite(det)) continue;  // mirrored/flat
    // M M^T / det M
    n11 += (x.x * x.x + y.x * y.x) / det;
    n12 += (x.x * x.y + y.x * y.y) / det;
    n22 += (x.y * x.y + y.y * y.y) / det;
    ++used;
  }
  if (used == 0) return {};
  const double det_n = n11 * n22 - n12 * n12;
  if (!(det_n > 0.0)) return {};
  const double s = std::sqrt(det_n);
  n11 /= s, n12 /= s, n22 /= s;  // det 1
  // sqrt of a 2x2 SPD matrix with det 1: (N + I) / sqrt(tr N + 2); its inverse swaps the diagonal.
  const double k = std::sqrt(n11 + n22 + 2.0);
  const double r11 = (n11 + 1.0) / k, r12 = n12 / k, r22 = (n22 + 1.0) / k;
  return {r22, -r12, -r12, r11};
}

std::vector<MarkedSegment> FrameMeasurement::missing() const {
  std::vector<MarkedSegment> m;
  for (int i = 0; i < kMarkedSegmentCount; ++i)
    if (!markers[static_cast<std::size_t>(i)]) m.push_back(static_cast<MarkedSegment>(i));
  return m;
}

FrameMeasurement measureFromQuads(const std::vector<MarkerQuad>& detected,
                                  const MarkerSetup& setup, bool rectify) {
  FrameMeasurement f;
  for (const auto& q : detected) {
    bool used = false;
    for (int i = 0; i < kMarkedSegmentCount; ++i) {
      if (q.id != setup.ids[static_cast<std::size_t>(i)]) continue;
      used = true;
      auto& slot = f.markers[static_cast<std::size_t>(i)];
      if (quadArea(q) <= 0.0) break;  // seen mirrored or degenerate: not a usable marker
      if (!slot || std::abs(quadArea(q)) > std::abs(quadArea(*slot))) slot = q;
    }
    if (!used) f.other_ids.push_back(q.id);
  }
  std::vector<MarkerQuad> found;
  for (const auto& m : f.markers)
    if (m) found.push_back(*m);
  const Mat2 r = rectify ? calcRectification(found) : Mat2{};  // D-IMAGING-3
  const auto axis = [&](MarkedSegment s) { return calcMarkerAxis(*f.markers[static_cast<std::size_t>(s)], r); };
  const auto has = [&](MarkedSegment s) { return f.markers[static_cast<std::size_t>(s)].has_value(); };
  if (has(MarkedSegment::Trunk) && has(MarkedSegment::UpperArm))
    f.shoulder_rad = wrapShoulderAngle(calcForwardRotation(
        axis(MarkedSegment::Trunk), axis(MarkedSegment::UpperArm), setup.facing));
  if (has(MarkedSegment::UpperArm) && has(MarkedSegment::Forearm))
    f.elbow_rad = calcForwardRotation(axis(MarkedSegment::UpperArm), axis(MarkedSegment::Forearm),
                                      setup.facing);
  return f;
}

std::string describeMissing(const FrameMeasurement& frame, const MarkerSetup& setup) {
  const auto missing = frame.missing();
  if (missing.empty()) return {};
  std::string s;
  for (const auto seg : missing)
    s += (s.empty() ? "" : ", ") + toLabel(seg) + " marker (" + setup.dictionary + " id " +
         std::to_string(setup.idOf(seg)) + ")";
  s += " not found";
  std::string found;
  for (int i = 0; i < kMarkedSegmentCount; ++i)
    if (frame.markers[static_cast<std::size_t>(i)])
      found += (found.empty() ? "" : ", ") + toLabel(static_cast<MarkedSegment>(i)) + " (id " +
               std::to_string(setup.ids[static_cast<std::size_t>(i)]) + ")";
  s += "; found: " + (found.empty() ? std::string("no marker of the setup") : found);
  if (!frame.other_ids.empty()) {
    s += "; other ids seen:";
    for (int id : frame.other_ids) s += " " + std::to_string(id);
  }
  return s;
}

}  // namespace exo::imaging
