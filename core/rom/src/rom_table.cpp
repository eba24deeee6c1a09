#include <cmath>

#include "exo/rom/rom_map.hpp"

namespace exo::rom {

CsvTable makeRomEnvelopeTable(const RomMap& map) {
  auto deg = [](double rad) { return std::round(radToDeg(rad) * 1e6) / 1e6; };
  CsvTable t{{"theta_h_deg", "theta_s_max_deg"}, std::vector<std::vector<double>>(2)};
  for (std::size_t ih = 0; ih < map.h_rad.size(); ++ih) {
    if (!map.envelope_valid[ih]) continue;
    t.columns[0].push_back(deg(map.h_rad[ih]));
    t.columns[1].push_back(deg(map.envelope_s_rad[ih]));
  }
  return t;
}

}  // namespace exo::rom
