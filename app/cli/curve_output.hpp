#pragma once
// What `exostudio-cli curve` writes (docs/cli.md): the JSON object and the text report of a
// mechanism's curve, metrics and sensitivities, with a wearer also the load and the assist
// fraction. Parameters and sensitivities are shown per display unit of the parameter.

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/torque/metrics.hpp"
#include "output.hpp"
#include "part_flags.hpp"
#include "plot_flags.hpp"
#include "preset_flags.hpp"
#include "wearer_flags.hpp"

namespace exo::cli {

struct CurveFlags {
  PresetFlags preset;
  WearerFlags wearer;
  ArmLoadFlags arm;
  double step_deg = 1.0;
  double task_deg = 120.0;
  OutputFlags out;
  PlotFlags plot;
};

/// What curve computes for its flags.
struct CurveOutcome {
  std::optional<Wearer> wearer;  ///< given by --height and --weight
  LoadCase load;                 ///< the arm's load case (elbow, tool, parts, task angle)
  Configured c;                  ///< the preset with --set (and the wearer's tau_low)
  std::vector<double> grid;      ///< angles of the curve (rad)
  std::vector<double> grid_deg;  ///< the same in deg, cleaned (cleanDeg)
  torque::Curve curve;
  torque::Metrics metrics;
  std::vector<torque::Sensitivity> sens;
  std::vector<double> load_curve;               ///< with a wearer: the load over the grid
  std::vector<std::optional<double>> fraction;  ///< with a wearer: assist / load
};

/// The --json object.
nlohmann::json curveJson(const CurveFlags& f, const CurveOutcome& o);

/// The text report on stdout.
void printCurveText(const CurveOutcome& o);

}  // namespace exo::cli
