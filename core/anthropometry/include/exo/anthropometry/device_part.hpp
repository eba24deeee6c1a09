#pragma once
// A device part carried by the arm (cuff, arm link, pulley housing): a plain point mass, or a
// mesh from the device's CAD with its own centre of mass and inertia. SPEC section 3: the parts
// add their mass and COM to the load torque's sum; here they are reduced to what the planar
// sagittal model needs (resolvePart).
//
// Segment axes (the frame a part is placed in; docs/decisions.md D-PART-2): origin at the
// segment's proximal joint (the shoulder for the upper arm, the elbow for the forearm), x along
// the segment towards its distal end, y in the sagittal plane at +90 deg from x (forward when
// the arm hangs, up when it is held forward), z = x cross y, parallel to the flexion axis. A
// part's offset puts the point mass, or the mesh's own origin, at (offset, 0, 0); a mesh is
// turned by its rotation first. A mesh's mass properties are stored per unit density, so a
// change of material or of a typed mass needs no new read of the file (D-PART-3). No assimp
// here: reading a mesh file is core/parts (exo/parts/mesh_part.hpp).

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "exo/common/param.hpp"

namespace exo {

/// The segment a part rides on.
enum class ArmSegment { kUpperArm, kForearm };

/// "upper_arm", "forearm".
std::string toString(ArmSegment segment);
/// Parses "upper_arm" or "forearm" (InputError, field "segment", otherwise).
ArmSegment parseArmSegment(std::string_view text);

/// A mesh part's shape, as read once from its file: mass properties at unit density
/// (1 kg/m^3) in the mesh's own axes, metres.
struct PartMesh {
  std::string file;      ///< the file it was read from (provenance; never read again by the model)
  std::string unit;      ///< the unit the file was read in: "mm", "m" or "in"
  std::string material;  ///< the material the part's mass came from; empty: a typed mass
  double volume_m3 = 0.0;
  std::array<double, 3> com_m{};       ///< centre of mass in the mesh's axes (m)
  std::array<double, 6> inertia_m5{};  ///< about the COM per unit density: xx yy zz xy yz zx
  /// Mesh axes to segment axes: turned about x, then y, then z (rad).
  std::array<double, 3> rotation_rad{};
  bool operator==(const PartMesh&) const = default;
};

/// One part on the arm. SI units.
struct DevicePart {
  DevicePart() = default;
  /// A point mass `mass_kg` at `distance_m` along `segment`.
  DevicePart(std::string part_name, double mass, double distance,
             ArmSegment on = ArmSegment::kUpperArm)
      : name(std::move(part_name)), mass_kg(mass), distance_m(distance), segment(on) {}

  std::string name;      ///< e.g. "cuff"
  double mass_kg = 0.0;  ///< the part's mass (a mesh's: its material's density x volume, or typed)
  double distance_m = 0.0;  ///< offset along the segment from its proximal joint (m)
  ArmSegment segment = ArmSegment::kUpperArm;
  std::optional<PartMesh> mesh;  ///< empty: a point mass at the offset
  bool operator==(const DevicePart&) const = default;
};

/// What a part puts on its segment, in the segment's axes (see the top of this file).
struct PartLoad {
  ArmSegment segment = ArmSegment::kUpperArm;
  double mass_kg = 0.0;
  double along_m = 0.0;       ///< COM along the segment from its proximal joint (x)
  double normal_m = 0.0;      ///< COM off the segment's axis in the sagittal plane (y)
  double inertia_kgm2 = 0.0;  ///< about the COM, about the axis parallel to the flexion axis (z)
};

/// Places the part (no checks: checkLoadCase checks the parts of a load case).
PartLoad resolvePart(const DevicePart& part);

/// Metadata of a mesh part's placement: "device_rotation_rad" (-180 to 180 deg, each of the
/// three angles) and "device_normal_m" (the COM off the segment's axis, -0.2 to 0.2 m).
const std::vector<ParamMeta>& devicePartParams();
namespace device_part_param {
enum : std::size_t { kRotation = 0, kNormal };
}

}  // namespace exo
