#pragma once
// Loading a mesh file through assimp (STL, OBJ, PLY, glTF 2.0, 3MF where Debian's assimp reads
// it). Every mesh of the scene is joined into one, with its node transforms applied and
// identical vertices merged, then scaled from the file's unit to metres.

#include <string>

#include "exo/geometry/mesh.hpp"

namespace exo::geometry {

/// The length unit a mesh file's coordinates are in; CAD files carry no unit the loader can
/// trust, so the user chooses it.
enum class LengthUnit { kMillimetre, kMetre, kInch };

/// Metres per unit.
double metresPer(LengthUnit unit);

/// Reads `path`. Throws InputError (field "mesh") naming the file and the problem when assimp
/// cannot read it or the scene has no triangles.
Mesh loadMesh(const std::string& path, LengthUnit unit);

}  // namespace exo::geometry
