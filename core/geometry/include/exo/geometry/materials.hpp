#pragma once
// Densities of the materials a shoulder exoskeleton's arm-borne parts are made of. Solid
// material: a 3D print with partial infill weighs less, so a mass typed by the user overrides
// the table (the part's own mass wins over its material).

#include <string>
#include <string_view>
#include <vector>

namespace exo::geometry {

struct Material {
  std::string name;   ///< key used by files and the CLI, e.g. "al6061"
  std::string title;  ///< e.g. "Aluminium 6061-T6"
  double density_kg_m3 = 0.0;
  std::string source;  ///< where the density comes from
};

/// The table, in a fixed order.
const std::vector<Material>& materials();

/// The material named `name`. Throws InputError (field "material") listing the names.
const Material& findMaterial(std::string_view name);

}  // namespace exo::geometry
