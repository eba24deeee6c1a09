// The CSV, JSON and text of `exostudio-cli export` (export_output.hpp).

#include "export_output.hpp"

#include <cstdio>
#include <iostream>

#include "exo/common/units.hpp"
#include "exo/config/codec.hpp"
#include "exo/config/config_file.hpp"

namespace exo::cli {
namespace {

using namespace exo::config;
using namespace exo::project;

// The free mode, then the levels.
std::vector<Level> exportLevelRows(const DeviceConfig& config) {
  std::vector<Level> rows{*config.free_mode};
  rows.insert(rows.end(), config.levels.begin(), config.levels.end());
  return rows;
}

}  // namespace

CsvTable exportLevelTable(const DeviceConfig& config) {
  CsvTable csv{{"level", "peak_torque_Nm", "nut_travel_m", "spring_extension_m",
                "spindle_angle_rad", "motor_target_counts"},
               {}};
  csv.columns.assign(6, {});
  for (const Level& l : exportLevelRows(config)) {
    csv.columns[0].push_back(l.level);
    csv.columns[1].push_back(l.peak_torque_Nm);
    csv.columns[2].push_back(l.nut_travel_m);
    csv.columns[3].push_back(l.spring_extension_m);
    csv.columns[4].push_back(l.spindle_angle_rad);
    csv.columns[5].push_back(static_cast<double>(l.motor_target_counts));
  }
  return csv;
}

nlohmann::json exportJson(const ExportFlags& f, const ExportShown& r) {
  const project::ExportReport& outcome = r.report;
  const BuiltConfig& built = *outcome.built;
  nlohmann::json j;
  j["command"] = "export";
  j["inputs"] = {{"wearer", wearerInputsJson(r.wearer)},
                 {"device", f.device},
                 {"preset", r.preset_name},
                 {"task_deg", f.task_deg ? nlohmann::json(*f.task_deg) : nlohmann::json(nullptr)},
                 {"beta_deg", f.beta_deg ? nlohmann::json(*f.beta_deg) : nlohmann::json(nullptr)},
                 {"set", f.sets},
                 {"output", f.output},
                 {"key_dir", r.key_dir}};
  j["output_path"] = f.output;
  j["format_version"] = kFormatVersion;
  j["sha256"] = outcome.sha256;
  j["key_id"] = outcome.key_id;
  j["body"] = toBody(built.config);
  if (built.levels) j["levels_model"] = built.levels->model;
  j["previous_path"] =
      outcome.previous_path ? nlohmann::json(*outcome.previous_path) : nlohmann::json(nullptr);
  j["replaced_unreadable"] = outcome.replaced_unreadable;
  nlohmann::json changes = nlohmann::json::array();
  for (const FieldChange& c : outcome.changes)
    changes.push_back({{"path", c.path}, {"text", c.text}});
  j["changes"] = changes;
  return j;
}

void printExportText(const ExportFlags& f, const ExportShown& r) {
  const project::ExportReport& outcome = r.report;
  const DeviceConfig& config = outcome.built->config;
  std::cout << "Wrote " << f.output << " (format version " << kFormatVersion << ", sha256 "
            << outcome.sha256 << ", signed with key " << outcome.key_id << ")\n";
  if (config.device.kind == DeviceKind::SemiActive) {
    std::printf("PATA %.1f deg, beta %.1f deg; arm load at 90 deg %.3f N m\n",
                radToDeg(config.pata->pata_rad), radToDeg(config.pata->beta_rad),
                config.wearer.load_torque_90deg_Nm);
    std::printf("%-6s %-7s %10s %9s %10s %14s\n", "level", "name", "torque_Nm", "nut_mm",
                "spring_mm", "motor_counts");
    for (const Level& l : exportLevelRows(config))
      std::printf("%-6d %-7s %10.3f %9.3f %10.3f %14lld\n", l.level, l.name.c_str(),
                  l.peak_torque_Nm, l.nut_travel_m * 1e3, l.spring_extension_m * 1e3,
                  static_cast<long long>(l.motor_target_counts));
  } else {
    std::cout << "Settings sheet for " << toString(config.device.kind) << " ("
              << config.device.model << ")\n";
  }
  if (outcome.previous_path) {
    std::cout << "The file it replaced is kept as " << *outcome.previous_path << ".";
    if (outcome.replaced_unreadable)
      std::cout << " It was not a readable device configuration.\n";
    else if (outcome.changes.empty())
      std::cout << " Nothing changed by meaning.\n";
    else
      std::cout << " Changes by meaning:\n";
    for (const FieldChange& c : outcome.changes)
      std::cout << "  " << c.path << ": " << c.text << "\n";
  }
}

}  // namespace exo::cli
