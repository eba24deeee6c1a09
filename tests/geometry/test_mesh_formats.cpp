// Cube, cylinder, sphere and torus written in every supported format (assimp's exporters), read
// back through loadMesh in the format's default unit, and checked against their closed forms:
// volume, COM and inertia within 0.5 %. The meshes are polyhedra inscribed in the curved solids;
// an inscribed N-gon falls short of its circle's area by about (2 pi / N)^2 / 6 (0.16 % for
// N = 64, the torus's tube), and the errors of two curved directions add. Measured: cylinder
// (256 around) -0.01 % volume, 0.02 % inertia; sphere (128 x 64) -0.10 %, 0.18 %; torus
// (128 x 64) -0.20 %, 0.26 % (D-MESH-4). 0.5 % passes with margin and still catches a wrong
// unit, a lost strip of triangles or a wrong formula (each at least a few per cent).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "exo/geometry/mass_properties.hpp"
#include "exo/geometry/mesh_check.hpp"
#include "exo/geometry/mesh_load.hpp"
#include "exo/testing/scratch_dir.hpp"
#include "mesh_writers.hpp"
#include "shapes.hpp"

namespace exo::geometry::test {
namespace {

constexpr double kTolerance = 0.005;

struct Case {
  Mesh mesh;
  Analytic expected;
  Eigen::Vector3d offset_m;  // the solid is moved by this before writing
};

std::vector<Case> cases() {
  // Sizes of arm-borne parts (a cuff, a housing), placed away from the origin.
  const Eigen::Vector3d off(0.03, -0.02, 0.05);
  return {{makeBox(0.04, 0.06, 0.1), analyticBox(0.04, 0.06, 0.1), off},
          {makeCylinder(0.025, 0.08, 256), analyticCylinder(0.025, 0.08), off},
          {makeSphere(0.03, 128, 64), analyticSphere(0.03), off},
          {makeTorus(0.04, 0.012, 128, 64), analyticTorus(0.04, 0.012), off}};
}

// Volume and every inertia component within kTolerance relative to the largest moment; the COM
// within kTolerance of the part's size.
void expectMatches(const MassProperties& p, const Analytic& a, const Eigen::Vector3d& com_m,
                   const Eigen::Matrix3d& rotation, double size_m, const std::string& what) {
  const double rho = 1000.0;
  const double mass = rho * a.volume_m3;
  EXPECT_NEAR(p.volume_m3, a.volume_m3, kTolerance * a.volume_m3) << what;
  EXPECT_NEAR(p.mass_kg, mass, kTolerance * mass) << what;
  EXPECT_LT((p.com_m - com_m).norm(), kTolerance * size_m) << what;
  const Eigen::Matrix3d expected = mass * rotation * a.inertia_per_kg_m2 * rotation.transpose();
  const double largest = expected.diagonal().maxCoeff();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(p.inertia_com_kgm2(i, j), expected(i, j), kTolerance * largest)
          << what << " I(" << i << "," << j << ")";
}

TEST(MeshFormats, EveryShapeInEveryFormatMatchesItsClosedForm) {
  const std::string dir = exo::testing::scratchDir("formats");
  for (const Case& c : cases()) {
    const Mesh moved = transformed(c.mesh, Eigen::Matrix3d::Identity(), c.offset_m);
    const double size = largestExtent(c.mesh);
    for (const FileFormat& f : allFormats()) {
      const std::string path = dir + "/" + c.expected.name + "_" + f.exporter_id + f.extension;
      writeMesh(moved, path, f);
      ASSERT_EQ(defaultUnitFor(path), f.unit) << path;
      const Mesh m = loadMesh(path, defaultUnitFor(path));
      const MeshCheck check = checkMesh(m);
      ASSERT_TRUE(check.solid()) << path << ": "
                                 << (check.problems().empty() ? "" : check.problems()[0]);
      EXPECT_EQ(m.triangles.size(), c.mesh.triangles.size()) << path;
      EXPECT_EQ(m.vertices.size(), c.mesh.vertices.size()) << path << " (welded by position)";
      EXPECT_TRUE(findSizeWarnings(m, f.unit).empty()) << path;
      expectMatches(calcSolidMassProperties(m, 1000.0), c.expected, c.expected.com_m + c.offset_m,
                    Eigen::Matrix3d::Identity(), size, path);
      std::filesystem::remove(path);
    }
  }
}

// The exact polyhedron would match far closer than 0.5 %: the tolerance is the polygon's, not
// the integration's. Halving the resolution must make the error grow about four times.
TEST(MeshFormats, TheErrorIsThePolygonsAndShrinksAsOneOverNSquared) {
  const Analytic a = analyticCylinder(0.025, 0.08);
  const double coarse =
      1.0 - calcMassProperties(makeCylinder(0.025, 0.08, 32), 1.0).volume_m3 / a.volume_m3;
  const double fine =
      1.0 - calcMassProperties(makeCylinder(0.025, 0.08, 64), 1.0).volume_m3 / a.volume_m3;
  const double pi = 3.14159265358979323846;
  EXPECT_NEAR(coarse, 1.0 - 32 * std::sin(2 * pi / 32) / (2 * pi), 1e-12);
  EXPECT_NEAR(coarse / fine, 4.0, 0.05);
}

TEST(MeshFormats, ATranslatedAndRotatedFileGivesTheMovedComAndTurnedInertia) {
  const std::string dir = exo::testing::scratchDir("moved");
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.12, 0.05, -0.3);
  for (const Case& c : cases()) {
    const Mesh moved = transformed(c.mesh, r, t);
    for (const FileFormat& f : {allFormats()[1], allFormats()[6]}) {  // binary STL (mm), GLB (m)
      const std::string path = dir + "/" + c.expected.name + f.extension;
      writeMesh(moved, path, f);
      const Mesh m = loadMesh(path, f.unit);
      expectMatches(calcSolidMassProperties(m, 1000.0), c.expected, r * c.expected.com_m + t, r,
                    largestExtent(c.mesh), path);
    }
  }
}

TEST(MeshFormats, AFileReadInAnotherUnitScalesVolumeByTheCube) {
  const std::string dir = exo::testing::scratchDir("units");
  const FileFormat stl = allFormats()[1];
  const std::string path = dir + "/box.stl";
  writeMesh(makeBox(0.01, 0.02, 0.03), path, stl);  // 10 x 20 x 30 in the file
  const double mm = calcSolidMassProperties(loadMesh(path, LengthUnit::kMillimetre), 1.0).volume_m3;
  const double in = calcSolidMassProperties(loadMesh(path, LengthUnit::kInch), 1.0).volume_m3;
  EXPECT_NEAR(mm, 6e-6, 1e-12);
  EXPECT_NEAR(in / mm, 25.4 * 25.4 * 25.4, 1e-6 * 25.4 * 25.4 * 25.4);
}

}  // namespace
}  // namespace exo::geometry::test
