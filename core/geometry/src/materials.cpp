#include "exo/geometry/materials.hpp"

#include "exo/common/check.hpp"

namespace exo::geometry {

const std::vector<Material>& materials() {
  static const std::vector<Material> table = {
      {"al6061", "Aluminium 6061-T6", 2700.0,
       "ASM Aerospace Specification Metals, Aluminum 6061-T6 data sheet: 2.70 g/cm^3"},
      {"steel", "Structural steel", 7850.0,
       "EN 1993-1-1 (Eurocode 3), 3.2.6: unit mass 7850 kg/m^3"},
      {"ti6al4v", "Titanium Ti-6Al-4V", 4430.0,
       "ASM Aerospace Specification Metals, Titanium Ti-6Al-4V (Grade 5) data sheet: 4.43 g/cm^3"},
      {"cfrp", "Carbon-fibre laminate (epoxy, ~60 % fibre)", 1550.0,
       "Hexcel HexPly 8552/IM7 product data: cured laminate 1.55-1.57 g/cm^3"},
      {"pa12", "PA12, laser-sintered", 930.0,
       "EOS PA 2200 material data sheet: density of laser-sintered part 0.93 g/cm^3"},
      {"abs", "ABS", 1040.0, "Ultimaker ABS technical data sheet: 1.04 g/cm^3 (ISO 1183)"},
      {"pla", "PLA", 1240.0, "NatureWorks Ingeo 4043D technical data sheet: 1.24 g/cm^3"},
      {"tpu", "TPU (Shore 95A)", 1220.0, "Ultimaker TPU 95A technical data sheet: 1.22 g/cm^3"},
  };
  return table;
}

const Material& findMaterial(std::string_view name) {
  std::string names;
  for (const Material& m : materials()) {
    if (m.name == name) return m;
    names += (names.empty() ? "" : ", ") + m.name;
  }
  throw InputError("material", "unknown material '" + std::string(name) + "'; known: " + names);
}

}  // namespace exo::geometry
