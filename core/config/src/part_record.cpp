// A device part as the device file records it for the target (device_config.hpp, D-PART-8).

#include <string>

#include "exo/config/device_config.hpp"

namespace exo::config {

std::vector<PartRecord> partRecordsOf(const std::vector<DevicePart>& parts) {
  std::vector<PartRecord> out;
  out.reserve(parts.size());
  for (const DevicePart& part : parts) {
    const PartLoad placed = resolvePart(part);
    out.push_back({placed.segment, placed.mass_kg, placed.along_m});
  }
  return out;
}

std::vector<DevicePart> devicePartsOf(const std::vector<PartRecord>& records) {
  std::vector<DevicePart> out;
  out.reserve(records.size());
  for (std::size_t i = 0; i < records.size(); ++i)
    out.emplace_back("part " + std::to_string(i + 1), records[i].mass_kg, records[i].com_m,
                     records[i].segment);
  return out;
}

}  // namespace exo::config
