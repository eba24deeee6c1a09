#include "exo/geometry/mesh.hpp"

namespace exo::geometry {

Mesh transformed(const Mesh& mesh, const Eigen::Matrix3d& rotation,
                 const Eigen::Vector3d& translation) {
  Mesh out = mesh;
  for (auto& v : out.vertices) v = rotation * v + translation;
  return out;
}

}  // namespace exo::geometry
