// exostudio-cli rom: the simulated range of motion of a shoulder design (SPEC section 5, seed
// 001's kinematic models) beside the ROM measured in seeds 001 and 000, with the torque-side
// limits (zero-torque zones of a given curve, the 170 deg safety limit). docs/cli.md.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "command.hpp"
#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/reference.hpp"
#include "exo/rom/rom_map.hpp"
#include "exo/rom/torque_limits.hpp"
#include "exo/torque/bench_data.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/rom_plot.hpp"
#include "number_flags.hpp"
#include "output.hpp"
#include "plot_flags.hpp"
#include "rom_output.hpp"

namespace exo::cli {
namespace {

using namespace exo::rom;

// CLI flag of each metadata key; values are given in the metadata's display unit.
struct FlagOf {
  const char* key;
  const char* flag;
};
constexpr FlagOf kDesignFlags[] = {{"phi_rad", "--phi"}, {"dv_m", "--dv"},
                                   {"db_m", "--db"},     {"duser_m", "--duser"},
                                   {"dexo_m", "--dexo"}, {"arm_clearance_m", "--clearance"}};
constexpr FlagOf kLimitFlags[] = {{"exo_h_min_rad", "--exo-h-min"},
                                  {"exo_h_max_rad", "--exo-h-max"},
                                  {"exo_s_min_rad", "--exo-s-min"},
                                  {"exo_s_max_rad", "--exo-s-max"}};

std::string flagHelp(const ParamMeta& m) {
  return m.description + " (" + m.unit.symbol + ")";  // the range is appended by addNumberOption
}

// Sets `field` from its display value; an InputError names the flag as well as the field.
void setParam(const ParamMeta& m, const char* flag, double display, double& field) {
  field = m.unit.fromDisplay(display);
  try {
    checkParam(m, field);
  } catch (const InputError& e) {
    throw InputError(e.field(), std::string(flag) + ": " + e.what());
  }
}

// Columns angle_deg and torque_Nm (any order, other columns ignored): the bench-curve format,
// read by core's one CSV reader (torque::readMeasuredCurve).
void readTorqueCsv(const std::string& path, std::vector<double>& theta_rad,
                   std::vector<double>& torque_Nm) {
  try {
    torque::MeasuredCurve m = torque::readMeasuredCurve(path);
    printInputWarnings(m.warnings);  // rom's JSON has no warnings array
    theta_rad = std::move(m.theta_rad);
    torque_Nm = std::move(m.torque_Nm);
  } catch (const InputError& e) {
    throw InputError("torque_csv", std::string("torque curve ") + e.what());
  }
}

// The design and the exoskeleton's stops from their display values, each checked.
struct RomInputs {
  RomDesign design;
  ExoJointLimits limits;
};

RomInputs parseRomInputs(const RomFlags& f) {
  std::vector<double> dv = toValues(RomDesign{});
  const auto& dm = romDesignParams();
  for (std::size_t i = 0; i < dm.size(); ++i)
    setParam(dm[i], kDesignFlags[i].flag, f.design_display[i], dv[i]);
  RomInputs in{romDesignFromValues(dv), {}};
  ExoJointLimits& l = in.limits;
  double* lfields[] = {&l.h_min_rad, &l.h_max_rad, &l.s_min_rad, &l.s_max_rad};
  const auto& lm = exoJointLimitParams();
  for (std::size_t i = 0; i < lm.size(); ++i)
    setParam(lm[i], kLimitFlags[i].flag, f.limits_display[i], *lfields[i]);
  try {
    checkRomDesign(in.design);
  } catch (const InputError& e) {
    throw InputError(e.field(), std::string("--clearance: ") + e.what());
  }
  return in;
}

RomOutcome calcRomOutcome(const RomFlags& f, const RomInputs& in) {
  RomOutcome o;
  o.grid = makeRomGrid(degToRad(f.step_deg));
  if (!f.torque_csv.empty()) {
    std::vector<double> curve_theta, curve_tau;
    readTorqueCsv(f.torque_csv, curve_theta, curve_tau);
    o.zones = findZeroTorqueZones(in.design, curve_theta, curve_tau, f.zero_tol_Nm);
  }
  o.map = calcRomMap(in.design, in.limits, o.grid);
  o.ranges = calcRomRanges(in.design, in.limits);
  o.safety = calcSafetyCheck(in.design, o.ranges);
  const MeasuredRomTable& hit = measuredRomHitPose();
  const RomRanges& r = o.ranges;
  o.covers_sagittal = r.valid && r.sagittal_max.angle_rad >= hit.rows[0].with_rad;
  o.covers_horizontal = r.valid && r.horizontalRange() >= hit.rows[1].with_rad;
  return o;
}

void runRom(const RomFlags& f) {
  checkFiles(withPlotOutput(csvOutput(f.out), f.plot), {{"--torque-csv", f.torque_csv}},
             f.out.json);
  const RomOutcome o = calcRomOutcome(f, parseRomInputs(f));
  writeCsvIfAsked(f.out, romCsvTable(f, o.map));
  if (startPlot(f.plot)) {  // the range-of-motion view's plot
    widgets::CurvePlot plot;
    widgets::setupRomPlot(plot);
    widgets::showRom(plot, o.map, o.safety);
    writePlot(f.plot, plot, f.out.json);
  }
  if (f.out.json)
    printJson(romJson(f, o));
  else
    printRomText(f, o);
}

void registerRom(CLI::App& app) {
  static RomFlags flags;
  auto* cmd = app.add_subcommand(
      "rom", "Simulated shoulder range of motion of an exoskeleton design beside the measured ROM");
  const auto& dm = romDesignParams();
  flags.design_display.resize(dm.size());
  for (std::size_t i = 0; i < dm.size(); ++i) {
    flags.design_display[i] = dm[i].unit.toDisplay(dm[i].default_value);
    addNumberOption(cmd, kDesignFlags[i].flag, flags.design_display[i], rangeOf(dm[i]),
                    flagHelp(dm[i]));
  }
  const auto& lm = exoJointLimitParams();
  flags.limits_display.resize(lm.size());
  for (std::size_t i = 0; i < lm.size(); ++i) {
    flags.limits_display[i] = lm[i].unit.toDisplay(lm[i].default_value);
    addNumberOption(cmd, kLimitFlags[i].flag, flags.limits_display[i], rangeOf(lm[i]),
                    flagHelp(lm[i]));
  }
  addNumberOption(cmd, "--step-deg", flags.step_deg, rangeOf(romMapStepParam()), "Map step (deg)");
  cmd->add_option("--torque-csv", flags.torque_csv,
                  "Torque curve over the exoskeleton's sagittal angle (columns angle_deg, "
                  "torque_Nm) whose zero-torque zones are reported")
      ->type_name("FILE");
  addNumberOption(cmd, "--zero-tol-Nm", flags.zero_tol_Nm,
                  {"Zero-torque tolerance", 0.0, kZeroTolMax_Nm, "N m", ""},
                  "|torque| at or below this counts as zero (N m)");
  cmd->add_flag("--csv-map", flags.csv_map,
                "With --csv: write every map pose instead of the envelope");
  addOutputFlags(cmd, flags.out);
  addPlotFlags(cmd, flags.plot);
  cmd->callback([] { runRom(flags); });
}

}  // namespace
EXO_CLI_COMMAND(rom, registerRom);
}  // namespace exo::cli
