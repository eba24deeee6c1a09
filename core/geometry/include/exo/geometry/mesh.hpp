#pragma once
// A triangle mesh in metres: what a loaded CAD part or a generated arm segment is reduced to.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace exo::geometry {

struct Mesh {
  std::string name;                                     ///< the file's or the part's name
  std::vector<Eigen::Vector3d> vertices;                ///< metres
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< counter-clockwise seen from outside
};

/// The mesh moved by `rotation` then `translation` (x' = R x + t).
Mesh transformed(const Mesh& mesh, const Eigen::Matrix3d& rotation,
                 const Eigen::Vector3d& translation);

}  // namespace exo::geometry
