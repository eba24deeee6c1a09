// Every committed mesh of assets/meshes loads through loadMesh as the studio loads it (mm), is
// closed and outward, and the seed-000 arm link with its cuff weighs what the paper says.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "exo/geometry/mass_properties.hpp"
#include "exo/geometry/materials.hpp"
#include "exo/geometry/mesh_load.hpp"

namespace exo::geometry {
namespace {

const std::filesystem::path kMeshes = std::filesystem::path(EXOSTUDIO_ASSET_DIR) / "meshes";

std::vector<std::filesystem::path> committedMeshes() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(kMeshes))
    if (e.is_regular_file() && e.path().extension() == ".obj") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Closed and consistently oriented: every directed edge once, and its reverse once.
int countBadEdges(const Mesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  int bad = 0;
  for (const auto& [e, n] : edges) {
    const auto back = edges.find({e.second, e.first});
    if (n != 1 || back == edges.end() || back->second != 1) ++bad;
  }
  return bad;
}

TEST(Assets, EveryMeshLoadsClosedAndOutward) {
  const auto files = committedMeshes();
  ASSERT_GE(files.size(), 12u) << kMeshes;  // wearer (4), spring-cam (4), pulley (4), motorised
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const Mesh m = loadMesh(f.string(), LengthUnit::kMillimetre);
    ASSERT_GT(m.triangles.size(), 0u);
    EXPECT_EQ(countBadEdges(m), 0);
    const MassProperties p = calcMassProperties(m, 1000.0);
    EXPECT_GT(p.volume_m3, 0.0) << "inverted";
    Eigen::AlignedBox3d box;
    for (const auto& v : m.vertices) box.extend(v);
    // Millimetres read as millimetres: parts of 5 mm to 0.6 m, never metres read as mm.
    EXPECT_GT(box.sizes().maxCoeff(), 0.005);
    EXPECT_LT(box.sizes().maxCoeff(), 0.6);
  }
}

TEST(Assets, TheWearerArmHasTheReferenceLengths) {
  // Winter: upper arm 0.186 H, forearm 0.146 H, hand 0.108 H at H = 1.75 m, along +z from 0.
  const std::pair<const char*, double> segments[] = {
      {"upper_arm", 0.186}, {"forearm", 0.146}, {"hand", 0.108}};
  for (const auto& [name, fraction] : segments) {
    const Mesh m = loadMesh((kMeshes / "wearer" / (std::string(name) + ".obj")).string(),
                            LengthUnit::kMillimetre);
    Eigen::AlignedBox3d box;
    for (const auto& v : m.vertices) box.extend(v);
    EXPECT_NEAR(box.min().z(), 0.0, 1e-9) << name;
    EXPECT_NEAR(box.max().z(), fraction * 1.75, 1e-6) << name;
  }
}

// Seed 000: "the arm link (and cuff) between the shoulder hinge and the upper arm weighs
// 0.08 kg and generates around 0.1 Nm gravity moment" (D-ASSET-2: PA12 cuff, aluminium link;
// the moment with the arm horizontal, about the shoulder centre at the origin).
TEST(Assets, SeedZeroArmLinkAndCuffWeighWhatThePaperSays) {
  const MassProperties cuff = calcMassProperties(
      loadMesh((kMeshes / "spring_cam" / "cuff.obj").string(), LengthUnit::kMillimetre),
      findMaterial("pa12").density_kg_m3);
  const MassProperties link = calcMassProperties(
      loadMesh((kMeshes / "spring_cam" / "arm_link.obj").string(), LengthUnit::kMillimetre),
      findMaterial("al6061").density_kg_m3);
  const double mass = cuff.mass_kg + link.mass_kg;
  EXPECT_NEAR(mass, 0.08, 0.01);
  const double moment_Nm = 9.81 * (cuff.mass_kg * cuff.com_m.z() + link.mass_kg * link.com_m.z());
  EXPECT_NEAR(moment_Nm, 0.1, 0.015);
}

}  // namespace
}  // namespace exo::geometry
