#pragma once
// What `exostudio-cli rom` writes (docs/cli.md): the CSV table (the envelope, or every pose with
// --csv-map), the JSON object and the text report, from the command line as given and the ROM
// computed for it. The JSON echoes the inputs in the metadata's display units.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exo/common/csv.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/rom_map.hpp"
#include "exo/rom/torque_limits.hpp"
#include "output.hpp"
#include "plot_flags.hpp"

namespace exo::cli {

struct RomFlags {
  std::vector<double> design_display;  // in romDesignParams() order, display units
  std::vector<double> limits_display;  // in exoJointLimitParams() order
  double step_deg = 1.0;
  std::string torque_csv;
  double zero_tol_Nm = 1e-6;
  bool csv_map = false;
  OutputFlags out;
  PlotFlags plot;
};

/// What rom computes for its flags.
struct RomOutcome {
  rom::RomGrid grid;
  rom::RomMap map;
  rom::RomRanges ranges;
  rom::SafetyCheck safety;
  std::vector<rom::ZeroTorqueZone> zones;  ///< of --torque-csv (empty without it)
  /// The simulated ROM reaches what was measured with the device (rom::measuredRomHitPose()).
  bool covers_sagittal = false;
  bool covers_horizontal = false;
};

/// The CSV: the envelope by default, the whole map with --csv-map (docs/decisions.md D-ROM-9).
CsvTable romCsvTable(const RomFlags& f, const rom::RomMap& map);

/// The --json object.
nlohmann::json romJson(const RomFlags& f, const RomOutcome& o);

/// The text report on stdout.
void printRomText(const RomFlags& f, const RomOutcome& o);

}  // namespace exo::cli
