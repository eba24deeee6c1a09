#include "exo/geometry/mass_properties.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "exo/common/check.hpp"

namespace exo::geometry {
namespace {

/// Volume, first moment and second moment (integral of x x^T) of the unit-density solid.
struct Moments {
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
};

// The tetrahedron (0, a, b, c) has signed volume v = a.(b x c) / 6, centroid (a + b + c) / 4
// and integral of x x^T equal to v/20 (a a^T + b b^T + c c^T + s s^T) with s = a + b + c.
// Summed over the triangles of a closed surface, the origin's tetrahedra cancel outside the solid.
Moments integrate(const Mesh& mesh) {
  Moments m;
  const auto n = mesh.vertices.size();
  for (const auto& t : mesh.triangles) {
    if (t[0] >= n || t[1] >= n || t[2] >= n)
      throw InputError("mesh",
                       "mesh '" + mesh.name + "' has a triangle with a vertex index out of range");
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const double v = a.dot(b.cross(c)) / 6.0;
    const Eigen::Vector3d s = a + b + c;
    m.volume += v;
    m.first += v * s / 4.0;
    m.second +=
        v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  return m;
}

MassProperties fromMoments(const Moments& m, double density) {
  MassProperties p;
  p.volume_m3 = m.volume;
  p.mass_kg = density * m.volume;
  if (m.volume == 0.0) return p;
  p.com_m = m.first / m.volume;
  // Second moment about the COM, then I = tr(C) 1 - C.
  const Eigen::Matrix3d c = density * (m.second - m.volume * p.com_m * p.com_m.transpose());
  p.inertia_com_kgm2 = c.trace() * Eigen::Matrix3d::Identity() - c;
  return p;
}

}  // namespace

MassProperties calcMassProperties(const Mesh& mesh, double density_kg_m3) {
  requirePositive("density", "density_kg_m3", density_kg_m3, "kg/m^3");
  return fromMoments(integrate(mesh), density_kg_m3);
}

MassProperties calcMassPropertiesForMass(const Mesh& mesh, double mass_kg) {
  requirePositive("mass", "mass_kg", mass_kg, "kg");
  const Moments m = integrate(mesh);
  if (!(std::abs(m.volume) > 0.0))
    throw InputError(
        "mesh", "mesh '" + mesh.name + "' encloses no volume: a mass cannot be spread over it");
  return fromMoments(m, mass_kg / m.volume);
}

Eigen::Matrix3d inertiaAbout(const MassProperties& props, const Eigen::Vector3d& point) {
  const Eigen::Vector3d d = props.com_m - point;
  return props.inertia_com_kgm2 +
         props.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

PrincipalInertia calcPrincipalInertia(const Eigen::Matrix3d& inertia_kgm2) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia_kgm2);
  PrincipalInertia p;
  p.moments_kgm2 = solver.eigenvalues();
  p.axes = solver.eigenvectors();
  if (p.axes.determinant() < 0.0) p.axes.col(2) = -p.axes.col(2);
  return p;
}

}  // namespace exo::geometry
