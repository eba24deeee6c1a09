// Self-intersection of a triangle mesh. Two triangles that share no corner cross when an edge of
// one passes through the other's interior (for triangles in different planes, the ends of their
// common segment lie on edges of one or the other). Sharing one corner v, the common segment
// starts at v, and the triangles overlap beyond v exactly when the far edge of one of them
// pierces the other. Sharing an edge, they meet along it by construction and are not tested.
// "Passes through" is strict: the ends of the edge on opposite sides of the plane and the line
// through the edge inside all three sides, each by more than a rounding margin, so touching is not
// crossing. Candidate pairs are those whose bounding boxes overlap in a cell of a uniform grid.

#include "exo/geometry/self_intersection.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace exo::geometry {
namespace {

using Vec = Eigen::Vector3d;

// Signed volume of (a, b, c, d) times 6, zero when within rounding of zero. `scale` is a length
// of the configuration, so the margin scales with it.
int orient(const Vec& a, const Vec& b, const Vec& c, const Vec& d, double scale) {
  const double v = (b - a).cross(c - a).dot(d - a);
  const double margin = 1e-12 * scale * scale * scale;
  return v > margin ? 1 : (v < -margin ? -1 : 0);
}

bool segmentPiercesTriangle(const Vec& p, const Vec& q, const Vec& a, const Vec& b, const Vec& c,
                            double scale) {
  const int sp = orient(a, b, c, p, scale), sq = orient(a, b, c, q, scale);
  if (sp == 0 || sq == 0 || sp == sq) return false;
  const int s1 = orient(p, q, a, b, scale), s2 = orient(p, q, b, c, scale),
            s3 = orient(p, q, c, a, scale);
  return s1 != 0 && s1 == s2 && s2 == s3;
}

struct Box {
  Vec lo, hi;
};

struct Entry {
  std::uint64_t cell;
  std::uint32_t tri;
  bool operator<(const Entry& o) const { return cell != o.cell ? cell < o.cell : tri < o.tri; }
};

}  // namespace

SelfIntersections findSelfIntersections(const Mesh& mesh, std::size_t max_places,
                                        std::size_t max_pairs) {
  SelfIntersections out;
  const auto& V = mesh.vertices;
  const auto& T = mesh.triangles;
  if (T.size() < 2) return out;

  // Triangles with area (a degenerate one crosses nothing) and their boxes.
  std::vector<std::uint32_t> live;
  std::vector<Box> box(T.size());
  Vec lo = Vec::Constant(INFINITY), hi = Vec::Constant(-INFINITY);
  double extent_sum = 0.0;
  for (std::uint32_t i = 0; i < T.size(); ++i) {
    const Vec &a = V[T[i][0]], &b = V[T[i][1]], &c = V[T[i][2]];
    box[i] = {a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)};
    lo = lo.cwiseMin(box[i].lo);
    hi = hi.cwiseMax(box[i].hi);
    if ((b - a).cross(c - a).squaredNorm() == 0.0) continue;
    live.push_back(i);
    extent_sum += (box[i].hi - box[i].lo).maxCoeff();
  }
  if (live.size() < 2) return out;
  const double scale = (hi - lo).norm();
  // Cell edge: the mean triangle size, at least 1/1024 of the box (so cell ids fit in 3 x 21
  // bits and a few huge triangles do not make millions of cells).
  const double cell =
      std::max(extent_sum / static_cast<double>(live.size()), (hi - lo).maxCoeff() / 1024.0);
  if (!(cell > 0.0) || !std::isfinite(cell)) return out;
  auto cellOf = [&](const Vec& p) {
    std::array<std::uint64_t, 3> c{};
    for (int k = 0; k < 3; ++k)
      c[static_cast<std::size_t>(k)] =
          static_cast<std::uint64_t>(std::clamp(std::floor((p[k] - lo[k]) / cell), 0.0, 1048575.0));
    return c;
  };
  auto key = [](std::uint64_t x, std::uint64_t y, std::uint64_t z) {
    return (x << 42) | (y << 21) | z;
  };

  std::vector<Entry> entries;
  for (std::uint32_t i : live) {
    const auto c0 = cellOf(box[i].lo), c1 = cellOf(box[i].hi);
    const std::uint64_t n = (c1[0] - c0[0] + 1) * (c1[1] - c0[1] + 1) * (c1[2] - c0[2] + 1);
    if (entries.size() + n > kMaxGridEntries) {
      out.complete = false;
      return out;
    }
    for (std::uint64_t x = c0[0]; x <= c1[0]; ++x)
      for (std::uint64_t y = c0[1]; y <= c1[1]; ++y)
        for (std::uint64_t z = c0[2]; z <= c1[2]; ++z) entries.push_back({key(x, y, z), i});
  }
  std::sort(entries.begin(), entries.end());

  auto sharedCorners = [&](std::uint32_t i, std::uint32_t j, std::array<int, 2>& where) {
    int n = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (T[i][static_cast<std::size_t>(a)] == T[j][static_cast<std::size_t>(b)]) {
          if (n == 0) where = {a, b};
          ++n;
        }
    return n;
  };
  auto crosses = [&](std::uint32_t i, std::uint32_t j) {
    const Vec* p[3] = {&V[T[i][0]], &V[T[i][1]], &V[T[i][2]]};
    const Vec* q[3] = {&V[T[j][0]], &V[T[j][1]], &V[T[j][2]]};
    std::array<int, 2> corner{};
    const int shared = sharedCorners(i, j, corner);
    if (shared >= 2) return false;
    if (shared == 1) {  // the far edges: opposite the shared corner
      const int a = corner[0], b = corner[1];
      return segmentPiercesTriangle(*p[(a + 1) % 3], *p[(a + 2) % 3], *q[0], *q[1], *q[2], scale) ||
             segmentPiercesTriangle(*q[(b + 1) % 3], *q[(b + 2) % 3], *p[0], *p[1], *p[2], scale);
    }
    for (int e = 0; e < 3; ++e) {
      if (segmentPiercesTriangle(*p[e], *p[(e + 1) % 3], *q[0], *q[1], *q[2], scale)) return true;
      if (segmentPiercesTriangle(*q[e], *q[(e + 1) % 3], *p[0], *p[1], *p[2], scale)) return true;
    }
    return false;
  };

  for (std::size_t g = 0; g < entries.size();) {
    std::size_t end = g;
    while (end < entries.size() && entries[end].cell == entries[g].cell) ++end;
    for (std::size_t a = g; a < end; ++a)
      for (std::size_t b = a + 1; b < end; ++b) {
        const std::uint32_t i = entries[a].tri, j = entries[b].tri;
        const Box &bi = box[i], &bj = box[j];
        if ((bi.lo.array() > bj.hi.array()).any() || (bj.lo.array() > bi.hi.array()).any())
          continue;
        // Each pair once: in the cell holding the low corner of the boxes' overlap.
        const auto c = cellOf(bi.lo.cwiseMax(bj.lo));
        if (key(c[0], c[1], c[2]) != entries[g].cell) continue;
        if (out.pairs_tested == max_pairs) {
          out.complete = false;
          return out;
        }
        ++out.pairs_tested;
        if (!crosses(i, j)) continue;
        ++out.count;
        if (out.where_m.size() < max_places) {
          const Vec ci = (V[T[i][0]] + V[T[i][1]] + V[T[i][2]]) / 3.0;
          const Vec cj = (V[T[j][0]] + V[T[j][1]] + V[T[j][2]]) / 3.0;
          out.where_m.push_back((ci + cj) / 2.0);
        }
      }
    g = end;
  }
  return out;
}

}  // namespace exo::geometry
