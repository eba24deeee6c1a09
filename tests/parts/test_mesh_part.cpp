// Mesh parts on the arm (issue 12, "Parts on the arm"): a box written as an STL by the test
// weighs on the shoulder as the point mass at its centre of mass, and adds its own inertia plus
// the parallel-axis term.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/parts/mesh_part.hpp"
#include "exo/testing/box_stl.hpp"

using namespace exo;

namespace {

// An axis-aligned box [x0, x1] x [y0, y1] x [z0, z1] (mm) as an ASCII STL in the temp dir.
std::string writeBoxStl(const std::string& name, double x0, double x1, double y0, double y1,
                        double z0, double z1) {
  return exo::testing::writeBoxStl(
      (std::filesystem::temp_directory_path() / (name + ".stl")).string(), x0, x1, y0, y1, z0, z1);
}

Wearer defaultWearer() {
  return makeWearer({1.75, 70.0, Sex::Male, SegmentTableId::Winter2009});
}

// 60 x 40 x 20 mm box, x in [0, 60], y in [10, 50], z in [-10, 10]: COM (30, 30, 0) mm.
constexpr double kA = 0.06, kB = 0.04, kC = 0.02;

}  // namespace

TEST(MeshPart, ReadsTheBoxsVolumeAndCentreOfMass) {
  const auto path = writeBoxStl("exo_part_box", 0, 60, 10, 50, -10, 10);
  const PartMesh m = parts::readPartMesh(path, geometry::defaultUnitFor(path));  // STL: mm
  EXPECT_EQ(m.unit, "mm");
  EXPECT_NEAR(m.volume_m3, kA * kB * kC, 1e-12);
  EXPECT_NEAR(m.com_m[0], 0.03, 1e-12);
  EXPECT_NEAR(m.com_m[1], 0.03, 1e-12);
  EXPECT_NEAR(m.com_m[2], 0.0, 1e-12);
  // Per unit density: Izz = V (a^2 + b^2) / 12.
  EXPECT_NEAR(m.inertia_m5[2], kA * kB * kC * (kA * kA + kB * kB) / 12.0, 1e-15);
}

TEST(MeshPart, MaterialGivesTheMassAndATypedMassOverridesIt) {
  const auto path = writeBoxStl("exo_part_box_mass", 0, 60, 10, 50, -10, 10);
  const PartMesh shape = parts::readPartMesh(path, geometry::LengthUnit::kMillimetre);
  const DevicePart pla =
      parts::makeMeshPart("cuff", shape, ArmSegment::kUpperArm, 0.10, {"pla", std::nullopt});
  EXPECT_NEAR(pla.mass_kg, 1240.0 * kA * kB * kC, 1e-12);
  EXPECT_EQ(pla.mesh->material, "pla");
  const DevicePart typed = parts::withPartMass(pla, {"pla", 0.08});
  EXPECT_DOUBLE_EQ(typed.mass_kg, 0.08);
  EXPECT_TRUE(typed.mesh->material.empty());
  EXPECT_NEAR(parts::densityOf(typed), 0.08 / (kA * kB * kC), 1e-9);
  try {
    parts::withPartMass(pla, {"wood", std::nullopt});
    FAIL() << "an unknown material was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "material");
    EXPECT_NE(std::string(e.what()).find("wood"), std::string::npos);
  }
}

TEST(MeshPart, GivesTheTorqueOfThePointMassAtItsCom) {
  const Wearer w = defaultWearer();
  const auto path = writeBoxStl("exo_part_box_torque", 0, 60, 10, 50, -10, 10);
  const DevicePart part =
      parts::makeMeshPart("cuff", parts::readPartMesh(path, geometry::LengthUnit::kMillimetre),
                          ArmSegment::kUpperArm, 0.10, {"", 0.08});
  LoadCase with;
  with.device_masses = {part};
  // COM at 0.13 m along the upper arm and 0.03 m off its axis (forward when hanging).
  for (double deg : {0.0, 30.0, 90.0, 120.0, 170.0}) {
    const double t = degToRad(deg);
    const double extra = calcLoadTorque(w, with, t) - calcLoadTorque(w, {}, t);
    EXPECT_NEAR(extra, 0.08 * kGravity * (0.13 * std::sin(t) + 0.03 * std::cos(t)), 1e-12) << deg;
  }
  // Turned 90 deg about the segment's axis, the COM goes to z: the point mass on the axis.
  DevicePart turned = part;
  turned.mesh->rotation_rad = {kPi / 2, 0.0, 0.0};
  LoadCase point;
  point.device_masses = {{"cuff", 0.08, 0.13}};
  LoadCase rotated;
  rotated.device_masses = {turned};
  for (double deg : {20.0, 90.0, 135.0})
    EXPECT_NEAR(calcLoadTorque(w, rotated, degToRad(deg)), calcLoadTorque(w, point, degToRad(deg)),
                1e-12);
  // The curve (one sincos per block) and the peak follow the same moments.
  const std::vector<double> grid = makeAngleGrid(degToRad(1.0), kPi);
  const std::vector<double> curve = calcLoadCurve(w, with, grid);
  for (std::size_t i = 0; i < grid.size(); i += 17)
    EXPECT_NEAR(curve[i], calcLoadTorque(w, with, grid[i]), 1e-12);
}

TEST(MeshPart, AddsItsOwnInertiaAndTheParallelAxisTerm) {
  const Wearer w = defaultWearer();
  const auto path = writeBoxStl("exo_part_box_inertia", 0, 60, 10, 50, -10, 10);
  const DevicePart part =
      parts::makeMeshPart("cuff", parts::readPartMesh(path, geometry::LengthUnit::kMillimetre),
                          ArmSegment::kUpperArm, 0.10, {"", 0.08});
  LoadCase with;
  with.device_masses = {part};
  const double m = 0.08;
  const double own = m * (kA * kA + kB * kB) / 12.0;
  EXPECT_NEAR(calcArmInertia(w, with) - calcArmInertia(w, {}),
              own + m * (0.13 * 0.13 + 0.03 * 0.03), 1e-12);
  // Turned 90 deg about x: the flexion axis lies along the box's 40 mm side.
  DevicePart turned = part;
  turned.mesh->rotation_rad = {kPi / 2, 0.0, 0.0};
  with.device_masses = {turned};
  EXPECT_NEAR(calcArmInertia(w, with) - calcArmInertia(w, {}),
              m * (kA * kA + kC * kC) / 12.0 + m * 0.13 * 0.13, 1e-12);
}

TEST(MeshPart, AForearmMeshPartMovesWithTheElbow) {
  const Wearer w = defaultWearer();
  const double L = w.get(Segment::UpperArm).length_m;
  const auto path = writeBoxStl("exo_part_box_forearm", 0, 60, -20, 20, -10, 10);  // COM on axis
  const DevicePart part = parts::makeMeshPart(
      "wrist cuff", parts::readPartMesh(path, geometry::LengthUnit::kMillimetre),
      ArmSegment::kForearm, 0.15, {"", 0.1});
  LoadCase straight, bent;
  straight.device_masses = bent.device_masses = {part};
  bent.elbow_flexion_rad = degToRad(90.0);
  LoadCase bent_alone;
  bent_alone.elbow_flexion_rad = bent.elbow_flexion_rad;
  const double t = degToRad(90.0);
  EXPECT_NEAR(calcLoadTorque(w, straight, t) - calcLoadTorque(w, {}, t),
              0.1 * kGravity * (L + 0.18), 1e-12);
  // Upper arm forward, forearm straight up: the part sits above the elbow, at L horizontally.
  EXPECT_NEAR(calcLoadTorque(w, bent, t) - calcLoadTorque(w, bent_alone, t), 0.1 * kGravity * L,
              1e-12);
  const double own = 0.1 * (kA * kA + 0.04 * 0.04) / 12.0;
  EXPECT_NEAR(calcArmInertia(w, bent) - calcArmInertia(w, bent_alone),
              own + 0.1 * (L * L + 0.18 * 0.18), 1e-12);
}

TEST(MeshPart, AMeshInTheWrongUnitIsRefusedByItsCentreOfMass) {
  const Wearer w = defaultWearer();
  const auto path = writeBoxStl("exo_part_box_unit", 0, 60, 10, 50, -10, 10);
  // Read as metres, the box is 60 m long: its COM lies 30 m down an arm of 0.33 m.
  const DevicePart part =
      parts::makeMeshPart("cuff", parts::readPartMesh(path, geometry::LengthUnit::kMetre),
                          ArmSegment::kUpperArm, 0.10, {"", 0.08});
  LoadCase load;
  load.device_masses = {part};
  try {
    checkLoadCase(w, load);
    FAIL() << "a 60 m part was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cuff"), std::string::npos) << e.what();
  }
}

TEST(MeshPart, UnitsAndSegmentsParseOrNameTheValue) {
  EXPECT_EQ(geometry::parseLengthUnit("in"), geometry::LengthUnit::kInch);
  EXPECT_EQ(geometry::defaultUnitFor("arm.GLB"), geometry::LengthUnit::kMetre);
  EXPECT_EQ(parseArmSegment("forearm"), ArmSegment::kForearm);
  try {
    geometry::parseLengthUnit("cm");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "unit");
    EXPECT_NE(std::string(e.what()).find("'cm'"), std::string::npos);
  }
  EXPECT_THROW(parseArmSegment("hand"), InputError);
}
