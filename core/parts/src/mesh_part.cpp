#include "exo/parts/mesh_part.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/geometry/mass_properties.hpp"
#include "exo/geometry/materials.hpp"

namespace exo::parts {

std::string toString(geometry::LengthUnit unit) {
  switch (unit) {
    case geometry::LengthUnit::kMetre:
      return "m";
    case geometry::LengthUnit::kInch:
      return "in";
    case geometry::LengthUnit::kMillimetre:
      break;
  }
  return "mm";
}

geometry::LengthUnit parseLengthUnit(std::string_view text) {
  if (text == "mm") return geometry::LengthUnit::kMillimetre;
  if (text == "m") return geometry::LengthUnit::kMetre;
  if (text == "in") return geometry::LengthUnit::kInch;
  throw InputError("unit",
                   "unit '" + std::string(text) + "' is not accepted: expected mm, m or in");
}

geometry::LengthUnit defaultUnitFor(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // glTF 2.0 states its unit (metres); an STL, OBJ or PLY export carries none: CAD tools write mm.
  return ext == ".gltf" || ext == ".glb" ? geometry::LengthUnit::kMetre
                                         : geometry::LengthUnit::kMillimetre;
}

PartMesh readPartMesh(const std::string& path, geometry::LengthUnit unit) {
  const geometry::Mesh mesh = geometry::loadMesh(path, unit);
  const geometry::MassProperties props = geometry::calcMassProperties(mesh, 1.0);
  if (!(props.volume_m3 > 0.0))
    throw InputError("mesh", "mesh '" + path + "' encloses a volume of " +
                                 formatNumber(props.volume_m3) +
                                 " m^3: it is open or inside out, and has no mass to give a part");
  PartMesh out;
  out.file = path;
  out.unit = toString(unit);
  out.volume_m3 = props.volume_m3;
  for (int i = 0; i < 3; ++i) out.com_m[static_cast<std::size_t>(i)] = props.com_m[i];
  const Eigen::Matrix3d& j = props.inertia_com_kgm2;
  out.inertia_m5 = {j(0, 0), j(1, 1), j(2, 2), j(0, 1), j(1, 2), j(2, 0)};
  return out;
}

DevicePart withPartMass(DevicePart part, const PartMass& mass) {
  if (mass.mass_kg) {
    part.mass_kg = *mass.mass_kg;
    if (part.mesh) part.mesh->material.clear();  // typed: the material no longer says
    return part;
  }
  if (!part.mesh) return part;
  const geometry::Material& m = geometry::findMaterial(mass.material);
  part.mass_kg = m.density_kg_m3 * part.mesh->volume_m3;
  part.mesh->material = m.name;
  return part;
}

DevicePart makeMeshPart(const std::string& name, PartMesh shape, ArmSegment segment,
                        double distance_m, const PartMass& mass) {
  DevicePart part;
  part.name = name;
  part.segment = segment;
  part.distance_m = distance_m;
  part.mesh = std::move(shape);
  return withPartMass(std::move(part), mass);
}

double densityOf(const DevicePart& part) {
  return part.mesh && part.mesh->volume_m3 > 0.0 ? part.mass_kg / part.mesh->volume_m3 : 0.0;
}

}  // namespace exo::parts
