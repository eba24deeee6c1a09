#pragma once
// What `exostudio-cli export` writes besides the device file (docs/cli.md): the semi-active
// level table as CSV, the JSON object and the text report of what was written and what it
// replaced.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "exo/anthropometry/wearer.hpp"
#include "exo/common/csv.hpp"
#include "exo/project/export_device.hpp"
#include "output.hpp"
#include "part_flags.hpp"
#include "wearer_flags.hpp"

namespace exo::cli {

struct ExportFlags {
  WearerFlags wearer;
  std::string device = "semi-active";
  std::optional<std::string> preset;
  std::optional<double> task_deg, beta_deg;
  std::optional<double> target_tool_kg;  ///< the tool-inclusive target (D-FIT-10)
  PartFlags parts;                       ///< the device's parts on the arm (D-PART-8)
  std::optional<std::string> serial, model, firmware_min, firmware_max;
  std::vector<std::string> sets;
  std::string key_dir;
  std::string output;
  OutputFlags out;
};

/// What export wrote, for its output: project::exportDevice's report and the inputs it names.
struct ExportShown {
  WearerSpec wearer;
  std::string preset_name;       ///< --preset, or the device's default
  std::string key_dir;           ///< the directory of the signing key
  project::ExportReport report;  ///< written (the command throws a refusal before its output)
};

/// The CSV of a semi-active file: the free mode and the levels, one row each.
CsvTable exportLevelTable(const config::DeviceConfig& config);

/// The --json object.
nlohmann::json exportJson(const ExportFlags& f, const ExportShown& r);

/// The text report on stdout.
void printExportText(const ExportFlags& f, const ExportShown& r);

}  // namespace exo::cli
