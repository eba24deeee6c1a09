#pragma once
// Mass properties of a closed triangle mesh by the divergence theorem: each triangle and the
// origin span a signed tetrahedron, whose volume, first and second moments are summed. The
// result is exact for the polyhedron (no sampling); a mesh that is not closed gives a number
// that depends on the origin, which is why callers check the mesh first.

#include <Eigen/Core>

#include "exo/geometry/mesh.hpp"

namespace exo::geometry {

struct MassProperties {
  double volume_m3 = 0.0;  ///< signed: negative for an inverted (inside-out) mesh
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_com_kgm2 = Eigen::Matrix3d::Zero();  ///< about the COM, mesh axes
};

/// Uniform density (kg/m^3).
MassProperties calcMassProperties(const Mesh& mesh, double density_kg_m3);

/// Uniform density chosen so that the part weighs `mass_kg` (a mass typed by the user).
MassProperties calcMassPropertiesForMass(const Mesh& mesh, double mass_kg);

/// The inertia tensor about `point` (parallel-axis theorem), in the mesh's axes.
Eigen::Matrix3d inertiaAbout(const MassProperties& props, const Eigen::Vector3d& point);

/// Principal moments (ascending) and axes (columns, right-handed) of an inertia tensor.
struct PrincipalInertia {
  Eigen::Vector3d moments_kgm2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};
PrincipalInertia calcPrincipalInertia(const Eigen::Matrix3d& inertia_kgm2);

}  // namespace exo::geometry
