#pragma once
// Pairs of triangles of one mesh that cross each other. Candidate pairs come from a uniform grid
// over the bounding box (about one cell per triangle); each pair is tested exactly with signed
// volumes. Work is bounded (kMaxSelfIntersectionPairs pair tests, kMaxGridEntries cell entries);
// past the bound the result says it is incomplete.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "exo/geometry/mesh.hpp"

namespace exo::geometry {

constexpr std::size_t kMaxSelfIntersectionPairs = 20'000'000;
constexpr std::size_t kMaxGridEntries = 8'000'000;  // 16 bytes each: 128 MB

struct SelfIntersections {
  std::size_t count = 0;                 ///< crossing pairs found
  std::vector<Eigen::Vector3d> where_m;  ///< midpoint of the two centroids, the first few
  std::size_t pairs_tested = 0;
  bool complete = true;  ///< false when the work bound stopped the test
};

/// Triangles that share an edge are not tested against each other; triangles that share one
/// corner are tested for the far edge of either piercing the other; coplanar overlaps are not
/// detected (D-MESH-5). `max_places` bounds where_m, `max_pairs` the pair tests. Indices must be
/// in range.
SelfIntersections findSelfIntersections(const Mesh& mesh, std::size_t max_places,
                                        std::size_t max_pairs = kMaxSelfIntersectionPairs);

}  // namespace exo::geometry
