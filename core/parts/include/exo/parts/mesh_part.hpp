#pragma once
// A device part from the device's CAD: the mesh file is read once (core/geometry, through
// assimp), reduced to its mass properties at unit density, and kept in the part
// (exo::PartMesh); the part's mass comes from a material of geometry::materials() or is typed
// by the user, and a typed mass overrides the material (docs/decisions.md D-PART-3).

#include <optional>
#include <string>
#include <string_view>

#include "exo/anthropometry/device_part.hpp"
#include "exo/geometry/mesh_load.hpp"

namespace exo::parts {

// Units: geometry::toString, parseLengthUnit and defaultUnitFor (exo/geometry/mesh_load.hpp).

/// Reads `path` in `unit` and describes its shape (unit-density mass properties). InputError
/// naming the file when it cannot be read or encloses no volume (an open or inside-out mesh).
PartMesh readPartMesh(const std::string& path, geometry::LengthUnit unit);

/// What a mesh part's mass comes from: a material of the table, or a typed mass (kg).
struct PartMass {
  std::string material;           ///< used when mass_kg is empty
  std::optional<double> mass_kg;  ///< typed: overrides the material
};

/// A part named `name` on `segment`, its mesh's origin `distance_m` along it, from `shape`.
/// InputError: an unknown material (field "material").
DevicePart makeMeshPart(const std::string& name, PartMesh shape, ArmSegment segment,
                        double distance_m, const PartMass& mass);

/// The part with its mass taken again from `mass` (the material's density times the mesh's
/// volume, or the typed mass). A part without a mesh takes the typed mass only.
DevicePart withPartMass(DevicePart part, const PartMass& mass);

/// The density the part's mass stands for (kg/m^3): mass / volume; 0 without a mesh.
double densityOf(const DevicePart& part);

}  // namespace exo::parts
