#include "exo/common/units.hpp"
#include "exo/imaging/measure_media.hpp"

namespace exo::imaging {

CsvTable makeVideoAngleTable(const VideoMeasurement& v) {
  const std::size_t n = v.time_s.size();
  bool elbow_everywhere = true;
  for (std::size_t i = 0; i < n; ++i)
    if (v.shoulder_rad[i] && !v.elbow_rad[i]) elbow_everywhere = false;
  CsvTable table{{"time_s", "shoulder_deg"}, {{}, {}}};
  if (elbow_everywhere) {
    table.header.push_back("elbow_deg");
    table.columns.emplace_back();
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!v.shoulder_rad[i]) continue;
    table.columns[0].push_back(v.time_s[i]);
    table.columns[1].push_back(radToDeg(*v.shoulder_rad[i]));
    if (elbow_everywhere) table.columns[2].push_back(radToDeg(*v.elbow_rad[i]));
  }
  return table;
}

}  // namespace exo::imaging
