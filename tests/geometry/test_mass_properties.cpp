// Mass properties of meshes against closed forms (a box: V = abc, I_xx = m (b^2 + c^2) / 12).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "exo/common/check.hpp"
#include "exo/geometry/mass_properties.hpp"
#include "exo/geometry/mesh_load.hpp"
#include "shapes.hpp"

namespace exo::geometry {
namespace {

Mesh box(double a, double b, double c) {
  return test::makeBox(a, b, c);
}  // [0,a]x[0,b]x[0,c]

// A polyhedron's integrals are exact: only rounding remains (1e-12 relative).
TEST(MassProperties, ABoxMatchesItsClosedForm) {
  const double a = 0.04, b = 0.06, c = 0.1, rho = 2700.0;
  const MassProperties p = calcMassProperties(box(a, b, c), rho);
  const double m = rho * a * b * c;
  EXPECT_NEAR(p.volume_m3, a * b * c, 1e-12 * a * b * c);
  EXPECT_NEAR(p.mass_kg, m, 1e-12 * m);
  EXPECT_NEAR((p.com_m - Eigen::Vector3d(a / 2, b / 2, c / 2)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(p.inertia_com_kgm2(0, 0), m * (b * b + c * c) / 12, 1e-12 * m * c * c);
  EXPECT_NEAR(p.inertia_com_kgm2(1, 1), m * (a * a + c * c) / 12, 1e-12 * m * c * c);
  EXPECT_NEAR(p.inertia_com_kgm2(2, 2), m * (a * a + b * b) / 12, 1e-12 * m * c * c);
  EXPECT_NEAR(p.inertia_com_kgm2(0, 1), 0.0, 1e-12 * m * c * c);
}

TEST(MassProperties, AMovedBoxMovesItsComAndTurnsItsInertia) {
  const Mesh b0 = box(0.02, 0.05, 0.12);
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.3, -0.1, 0.25);
  const MassProperties p0 = calcMassPropertiesForMass(b0, 0.08);
  const MassProperties p1 = calcMassPropertiesForMass(transformed(b0, r, t), 0.08);
  EXPECT_NEAR(p1.mass_kg, 0.08, 1e-15);
  EXPECT_NEAR((p1.com_m - (r * p0.com_m + t)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((p1.inertia_com_kgm2 - r * p0.inertia_com_kgm2 * r.transpose()).norm(), 0.0, 1e-15);
  // Parallel axes: about the origin of the unmoved box.
  const Eigen::Matrix3d about0 = inertiaAbout(p0, Eigen::Vector3d::Zero());
  EXPECT_NEAR(about0(2, 2), p0.inertia_com_kgm2(2, 2) + 0.08 * (0.01 * 0.01 + 0.025 * 0.025),
              1e-15);
  const PrincipalInertia pr = calcPrincipalInertia(p1.inertia_com_kgm2);
  EXPECT_NEAR(pr.moments_kgm2.sum(), p0.inertia_com_kgm2.trace(), 1e-15);
  EXPECT_NEAR(pr.axes.determinant(), 1.0, 1e-12);
}

TEST(MassProperties, AnInvertedMeshHasANegativeVolume) {
  Mesh m = box(0.01, 0.01, 0.01);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  EXPECT_LT(calcMassProperties(m, 1000.0).volume_m3, 0.0);
}

TEST(MeshLoad, AnAsciiStlInMillimetresIsReadInMetres) {
  const auto path = std::filesystem::temp_directory_path() / "exo_test_box.stl";
  {
    const Mesh b = box(10.0, 20.0, 30.0);
    std::ofstream f(path);
    f << "solid box\n";
    for (const auto& t : b.triangles) {
      f << " facet normal 0 0 0\n  outer loop\n";
      for (auto i : t)
        f << "   vertex " << b.vertices[i].x() << ' ' << b.vertices[i].y() << ' '
          << b.vertices[i].z() << '\n';
      f << "  endloop\n endfacet\n";
    }
    f << "endsolid box\n";
  }
  const Mesh m = loadMesh(path.string(), LengthUnit::kMillimetre);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 8u);  // identical vertices joined
  EXPECT_NEAR(calcMassProperties(m, 1000.0).volume_m3, 6e-6, 1e-15);
  std::filesystem::remove(path);
}

TEST(MeshLoad, AFileAssimpCannotReadNamesTheFile) {
  const auto path = std::filesystem::temp_directory_path() / "exo_test_not_a_mesh.stl";
  std::ofstream(path) << "this is not a mesh";
  try {
    loadMesh(path.string(), LengthUnit::kMillimetre);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exo_test_not_a_mesh.stl"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace exo::geometry
