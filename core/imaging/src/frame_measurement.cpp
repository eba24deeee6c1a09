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
// A real camera is projective, though: J changes across the picture, and that change is most
// of the error (D-IMAGING-3). Parallel planes share one vanishing line, and once it is sent
// to infinity the view is affine, with one J for all markers. So the vanishing line is found
// first, as the one that makes the markers' shapes agree, then J as above.

#include "exo/imaging/frame_measurement.hpp"

#include <cmath>

#include "exo/common/units.hpp"

namespace exo::imaging {
namespace {
Vec2 mid(Vec2 p, Vec2 q) {
  return {(p.x + q.x) / 2.0, (p.y + q.y) / 2.0};
}
Vec2 sub(Vec2 p, Vec2 q) {
  return {p.x - q.x, p.y - q.y};
}
double norm(Vec2 v) {
  return std::hypot(v.x, v.y);
}
Vec2 unit(Vec2 v) {
  const double n = norm(v);
  return n > 0.0 ? Vec2{v.x / n, v.y / n} : Vec2{0.0, 0.0};
}
// Edge vectors of the marker's own frame in the image: x (left to right), y (top to bottom).
Vec2 xEdge(const MarkerQuad& q) {
  return sub(mid(q.corners[1], q.corners[2]), mid(q.corners[0], q.corners[3]));
}
Vec2 yEdge(const MarkerQuad& q) {
  return sub(mid(q.corners[3], q.corners[2]), mid(q.corners[0], q.corners[1]));
}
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
    const double det = x.x * y.y - y.x * x.y;                                  // det of M = [x y]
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

Vec2 VanishingLineMap::apply(Vec2 p) const {
  const Vec2 d = sub(p, centre);
  const double w = 1.0 + (l.x * d.x + l.y * d.y) / scale;
  return {centre.x + d.x / w, centre.y + d.y / w};
}

namespace {
// Residuals of the shape agreement for a candidate map: per marker the det-normalised shape
// N_i minus the mean (3 entries) and the two opposite-edge parallelism sines; then the
// regulariser. Empty when a marker folds over (the candidate is unusable).
constexpr double kRegularisation = 0.02;
std::vector<double> shapeResiduals(const std::vector<MarkerQuad>& quads,
                                   const VanishingLineMap& m) {
  std::vector<std::array<double, 3>> shapes;
  std::vector<double> r;
  for (const auto& q0 : quads) {
    MarkerQuad q = q0;
    for (auto& p : q.corners) p = m.apply(p);
    const Vec2 x = xEdge(q), y = yEdge(q);
    const double det = x.x * y.y - y.x * x.y;
    if (!(det > 0.0)) return {};
    shapes.push_back({(x.x * x.x + y.x * y.x) / det, (x.x * x.y + y.x * y.y) / det,
                      (x.y * x.y + y.y * y.y) / det});
    const auto sine = [](Vec2 a, Vec2 b) { return (a.x * b.y - a.y * b.x) / (norm(a) * norm(b)); };
    r.push_back(sine(sub(q.corners[1], q.corners[0]), sub(q.corners[2], q.corners[3])));
    r.push_back(sine(sub(q.corners[3], q.corners[0]), sub(q.corners[2], q.corners[1])));
  }
  std::array<double, 3> mean{0, 0, 0};
  for (const auto& s : shapes)
    for (std::size_t k = 0; k < 3; ++k) mean[k] += s[k] / static_cast<double>(shapes.size());
  for (const auto& s : shapes)
    for (std::size_t k = 0; k < 3; ++k) r.push_back(s[k] - mean[k]);
  r.push_back(kRegularisation * m.l.x);
  r.push_back(kRegularisation * m.l.y);
  return r;
}
double sumSq(const std::vector<double>& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return s;
}
}  // namespace

VanishingLineMap calcVanishingLineMap(const std::vector<MarkerQuad>& quads) {
  VanishingLineMap m;
  std::vector<MarkerQuad> usable;
  for (const auto& q : quads)
    if (quadArea(q) > 0.0) usable.push_back(q);
  if (usable.size() < 2) return m;
  for (const auto& q : usable)
    for (const auto& p : q.corners) m.centre = {m.centre.x + p.x, m.centre.y + p.y};
  const double n = 4.0 * static_cast<double>(usable.size());
  m.centre = {m.centre.x / n, m.centre.y / n};
  std::vector<double> r = shapeResiduals(usable, m);
  if (r.empty()) return m;
  double cost = sumSq(r), lambda = 1e-3;
  constexpr double kMaxL = 2.0;  // vanishing line at least scale/2 px from the markers' centre
  for (int iter = 0; iter < 30; ++iter) {
    // Numerical Jacobian (central differences) of the residuals in l.
    const double h = 1e-5;
    std::vector<double> jx, jy;
    VanishingLineMap a = m, b = m;
    a.l.x += h, b.l.x -= h;
    const auto ra = shapeResiduals(usable, a), rb = shapeResiduals(usable, b);
    a = m, b = m;
    a.l.y += h, b.l.y -= h;
    const auto rc = shapeResiduals(usable, a), rd = shapeResiduals(usable, b);
    if (ra.size() != r.size() || rb.size() != r.size() || rc.size() != r.size() ||
        rd.size() != r.size())
      break;
    double g11 = 0, g12 = 0, g22 = 0, b1 = 0, b2 = 0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const double dx = (ra[k] - rb[k]) / (2 * h), dy = (rc[k] - rd[k]) / (2 * h);
      g11 += dx * dx, g12 += dx * dy, g22 += dy * dy, b1 += dx * r[k], b2 += dy * r[k];
    }
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      const double a11 = g11 * (1 + lambda), a22 = g22 * (1 + lambda), det = a11 * a22 - g12 * g12;
      if (!(std::abs(det) > 0.0)) break;
      VanishingLineMap next = m;
      next.l = {m.l.x - (a22 * b1 - g12 * b2) / det, m.l.y - (a11 * b2 - g12 * b1) / det};
      const auto rn = norm(next.l) <= kMaxL ? shapeResiduals(usable, next) : std::vector<double>{};
      if (!rn.empty() && sumSq(rn) < cost) {
        m = next, r = rn, lambda *= 0.3, improved = true;
        const double old = cost;
        cost = sumSq(rn);
        if (old - cost < 1e-14) iter = 1000;  // converged
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return m;
}

std::vector<MarkedSegment> FrameMeasurement::missing() const {
  std::vector<MarkedSegment> m;
  for (int i = 0; i < kMarkedSegmentCount; ++i)
    if (!markers[static_cast<std::size_t>(i)]) m.push_back(static_cast<MarkedSegment>(i));
  return m;
}

FrameMeasurement measureFromQuads(const std::vector<MarkerQuad>& detected, const MarkerSetup& setup,
                                  bool rectify) {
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
  // D-IMAGING-3: optional tilt removal, projective then affine; the frame keeps the raw quads.
  std::array<std::optional<MarkerQuad>, kMarkedSegmentCount> work = f.markers;
  Mat2 r;
  if (rectify) {
    const VanishingLineMap vl = calcVanishingLineMap(found);
    found.clear();
    for (auto& m : work)
      if (m) {
        for (auto& p : m->corners) p = vl.apply(p);
        found.push_back(*m);
      }
    r = calcRectification(found);
  }
  const auto axis = [&](MarkedSegment s) {
    return calcMarkerAxis(*work[static_cast<std::size_t>(s)], r);
  };
  const auto has = [&](MarkedSegment s) {
    return f.markers[static_cast<std::size_t>(s)].has_value();
  };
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
