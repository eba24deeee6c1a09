// exostudio-cli curve: a mechanism's torque curve, its metrics and sensitivities, and with a
// wearer the load and the assist fraction (SPEC 4).

#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/torque/tables.hpp"
#include "number_flags.hpp"
#include "output.hpp"
#include "part_flags.hpp"
#include "plot_flags.hpp"
#include "preset_flags.hpp"
#include "torque_view_plot.hpp"
#include "wearer_flags.hpp"

namespace exo::cli {
namespace {

struct CurveFlags {
  PresetFlags preset;
  WearerFlags wearer;
  ArmLoadFlags arm;
  double step_deg = 1.0;
  double task_deg = 120.0;
  OutputFlags out;
  PlotFlags plot;
};

void runCurve(const CurveFlags& f) {
  checkFiles(withPlotOutput(csvOutput(f.out), f.plot), {{"--preset", f.preset.preset}}, f.out.json);
  if (!f.plot.path.empty() && !f.wearer.given())
    throw InputError("--plot",
                     "--plot draws the studio's torque view, the assist against the "
                     "wearer's load: give the wearer too (--height and --weight)");
  std::optional<Wearer> wearer;
  LoadCase load = makeArmLoad(f.arm);
  load.task_angle_rad = degToRad(f.task_deg);
  if (!load.device_masses.empty() && !f.wearer.given())
    throw InputError("--part",
                     "--part puts a device part on the wearer's arm: give the wearer "
                     "too (--height and --weight)");
  if (f.wearer.given()) {
    wearer = makeWearerFromFlags(f.wearer);
    checkLoadCase(*wearer, load);
  }
  const Configured c =
      configure(f.preset, wearer ? &*wearer : nullptr,  // tau_low follows the wearer and the parts
                AssistTarget{false, 0.0, load.device_masses});
  const std::vector<double> grid = makeAngleGrid(degToRad(f.step_deg), kPi);
  const torque::Curve curve = c.mech->calcCurve(c.params, grid);
  if (!curve.valid()) throw InputError("params", curve.invalid_reason);
  const torque::Metrics metrics = torque::calcMetrics(*c.mech, c.params);
  const auto sens = torque::calcSensitivities(*c.mech, c.params);
  std::vector<double> grid_deg;
  for (double t : grid) grid_deg.push_back(cleanDeg(t));
  std::vector<double> load_curve;
  std::vector<std::optional<double>> fraction;
  if (wearer) {
    load_curve = calcLoadCurve(*wearer, load, grid);
    fraction = torque::calcAssistFraction(curve, load_curve);
  }
  writeCsvIfAsked(f.out, torque::makeCurveTable(curve, wearer ? &load_curve : nullptr));
  if (startPlot(f.plot)) plotTorqueView(f.plot, wearer->spec, load, &c, f.out.json);

  const auto& metas = c.mech->params();
  if (f.out.json) {
    nlohmann::json j;
    j["command"] = "curve";
    j["inputs"] = presetInputsJson(f.preset, c);
    j["inputs"]["step_deg"] = f.step_deg;
    j["inputs"]["wearer"] = wearer ? wearerInputsJson(wearer->spec) : nlohmann::json(nullptr);
    j["inputs"]["elbow_deg"] = f.arm.elbow_deg;
    j["inputs"]["tool_kg"] = f.arm.tool_kg;
    j["inputs"]["task_deg"] = f.task_deg;
    j["mechanism"] = {{"id", c.mech->id()},
                      {"title", c.mech->title()},
                      {"energy_consistent", c.mech->isEnergyConsistent()}};
    j["preset"] = {{"name", c.preset.name},
                   {"title", c.preset.title},
                   {"description", c.preset.description},
                   {"source", c.preset.source}};
    j["params"] = paramsJson(*c.mech, c.params);
    nlohmann::json zones = nlohmann::json::array();
    for (const auto& z : metrics.zones)
      zones.push_back(
          {{"kind", z.kind}, {"from_deg", radToDeg(z.from_rad)}, {"to_deg", radToDeg(z.to_rad)}});
    j["metrics"] = {{"peak_torque_Nm", metrics.peak.torque_Nm},
                    {"pata_deg", radToDeg(metrics.peak.angle_rad)},
                    {"critical_angle_deg", metrics.critical_rad
                                               ? nlohmann::json(radToDeg(*metrics.critical_rad))
                                               : nlohmann::json(nullptr)},
                    {"zones", zones},
                    {"max_energy_J", metrics.max_energy_J}};
    nlohmann::json sj = nlohmann::json::array();
    for (std::size_t i = 0; i < sens.size(); ++i) {
      const double scale = metas[i].unit.scale;  // display units per SI unit
      auto opt = [&](const std::optional<double>& v, double factor) {
        return v ? nlohmann::json(*v * factor) : nlohmann::json(nullptr);
      };
      sj.push_back({{"key", sens[i].key},
                    {"unit", metas[i].unit.symbol},
                    {"dpeak_Nm_per_unit", opt(sens[i].dpeak_Nm, 1.0 / scale)},
                    {"dpata_deg_per_unit", opt(sens[i].dpata_rad, radToDeg(1.0) / scale)},
                    {"central", sens[i].central}});
    }
    j["sensitivities"] = sj;
    j["curve"] = {{"angle_deg", toJsonArray(grid_deg)},
                  {"torque_Nm", toJsonArray(curve.torque_Nm)},
                  {"energy_J", toJsonArray(curve.energy_J)}};
    if (wearer) {
      j["curve"]["load_Nm"] = toJsonArray(load_curve);
      nlohmann::json fr = nlohmann::json::array();
      for (const auto& v : fraction) fr.push_back(v ? nlohmann::json(*v) : nlohmann::json(nullptr));
      j["curve"]["assist_fraction"] = fr;
      j["device_parts"] = partEffectsJson(*wearer, load);
      const double load_at_pata = calcLoadTorque(*wearer, load, metrics.peak.angle_rad);
      j["wearer"] = {
          {"target_torque_Nm", calcAssistTarget(*wearer, {false, 0.0, load.device_masses})},
          {"load_at_pata_Nm", load_at_pata},
          {"assist_fraction_at_pata", load_at_pata > 0.0
                                          ? nlohmann::json(metrics.peak.torque_Nm / load_at_pata)
                                          : nlohmann::json(nullptr)}};
    }
    j["warnings"] = c.preset.warnings;
    printJson(j);
    return;
  }
  std::cout << c.mech->title() << "\nPreset " << c.preset.name << ": " << c.preset.title << "\n\n";
  std::printf("%-8s %-22s %12s %-5s\n", "key", "parameter", "value", "unit");
  for (std::size_t i = 0; i < metas.size(); ++i)
    std::printf("%-8s %-22s %12s %-5s\n", metas[i].key.c_str(), metas[i].label.c_str(),
                formatFixed(metas[i].unit.toDisplay(c.params[i]), metas[i].decimals + 2).c_str(),
                metas[i].unit.symbol.c_str());
  std::printf("\nPeak torque %.3f N m at PATA %.2f deg\n", metrics.peak.torque_Nm,
              radToDeg(metrics.peak.angle_rad));
  if (metrics.critical_rad)
    std::printf("Critical angle theta_c %.2f deg\n", radToDeg(*metrics.critical_rad));
  for (const auto& z : metrics.zones)
    std::printf("  %-9s %7.2f - %7.2f deg\n", z.kind.c_str(), radToDeg(z.from_rad),
                radToDeg(z.to_rad));
  std::printf(
      "Largest stored energy %.3f J\n\nSensitivities (per display unit of the parameter):\n",
      metrics.max_energy_J);
  std::printf("%-8s %16s %16s\n", "key", "dpeak (N m/u)", "dPATA (deg/u)");
  for (std::size_t i = 0; i < sens.size(); ++i) {
    const double scale = metas[i].unit.scale;
    std::printf(
        "%-8s %16s %16s  (u = %s)\n", sens[i].key.c_str(),
        sens[i].dpeak_Nm ? formatNumber(*sens[i].dpeak_Nm / scale, 5).c_str() : "-",
        sens[i].dpata_rad ? formatNumber(radToDeg(*sens[i].dpata_rad) / scale, 5).c_str() : "-",
        metas[i].unit.symbol.empty() ? "1" : metas[i].unit.symbol.c_str());
  }
  std::printf("\n%10s %11s %9s", "angle_deg", "torque_Nm", "energy_J");
  if (wearer) std::printf(" %9s %9s", "load_Nm", "assist_%");
  std::printf("\n");
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!(std::fmod(grid_deg[i] + 1e-9, 15.0) < 1e-6 || i + 1 == grid.size())) continue;
    std::printf("%10.1f %11.3f %9.3f", grid_deg[i], curve.torque_Nm[i], curve.energy_J[i]);
    if (wearer) {
      std::printf(" %9.3f %9s", load_curve[i],
                  fraction[i] ? formatFixed(100.0 * *fraction[i], 1).c_str() : "-");
    }
    std::printf("\n");
  }
  for (const auto& w : c.preset.warnings) std::cout << "warning: " << w << '\n';
}

void registerCurve(CLI::App& app) {
  static CurveFlags flags;
  auto* cmd = app.add_subcommand(
      "curve",
      "Torque curve of a mechanism preset, its metrics and sensitivities; with a wearer "
      "also the arm load and the assist fraction");
  addPresetFlags(cmd, flags.preset);
  addWearerFlags(cmd, flags.wearer, false);
  addArmLoadFlags(cmd, flags.arm, "Elbow flexion for the load (deg)");
  addNumberOption(cmd, "--step-deg", flags.step_deg, curveStepRange(),
                  "Angle step of the curve (deg)");
  addNumberOption(cmd, "--task-deg", flags.task_deg,
                  rangeOf(loadCaseParams()[load_case_param::kTaskAngle]),
                  "Shoulder flexion the task is held at, marked on --plot (deg)");
  addOutputFlags(cmd, flags.out);
  addPlotFlags(cmd, flags.plot);
  cmd->callback([] { runCurve(flags); });
}

}  // namespace
EXO_CLI_COMMAND(curve, registerCurve);
}  // namespace exo::cli
