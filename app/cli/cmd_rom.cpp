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

// JSON key of a metadata entry in display units: "phi_rad" -> "phi_deg", "dv_m" -> "dv_mm".
std::string displayKey(const ParamMeta& m) {
  const std::string base = m.key.substr(0, m.key.rfind('_'));
  return base + "_" + m.unit.symbol;
}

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

double roundDeg(double rad) {
  return std::round(radToDeg(rad) * 1e6) / 1e6;
}

std::string describe(RomCell c) {
  switch (c) {
    case RomCell::Free:
      return "end of the scan";
    case RomCell::ExoHorizontalLimit:
      return "exoskeleton's horizontal stop";
    case RomCell::ExoSagittalLimit:
      return "exoskeleton's sagittal stop";
    case RomCell::ArmHitsJoint:
      return "arm meets the horizontal joint";
  }
  return "";
}

void runRom(const RomFlags& f) {
  checkFiles(withPlotOutput(csvOutput(f.out), f.plot), {{"--torque-csv", f.torque_csv}},
             f.out.json);
  std::vector<double> dv = toValues(RomDesign{});
  const auto& dm = romDesignParams();
  for (std::size_t i = 0; i < dm.size(); ++i)
    setParam(dm[i], kDesignFlags[i].flag, f.design_display[i], dv[i]);
  const RomDesign d = romDesignFromValues(dv);
  ExoJointLimits l;
  double* lfields[] = {&l.h_min_rad, &l.h_max_rad, &l.s_min_rad, &l.s_max_rad};
  const auto& lm = exoJointLimitParams();
  for (std::size_t i = 0; i < lm.size(); ++i)
    setParam(lm[i], kLimitFlags[i].flag, f.limits_display[i], *lfields[i]);
  try {
    checkRomDesign(d);
  } catch (const InputError& e) {
    throw InputError(e.field(), std::string("--clearance: ") + e.what());
  }
  const RomGrid grid = makeRomGrid(degToRad(f.step_deg));
  std::vector<double> curve_theta, curve_tau;
  if (!f.torque_csv.empty()) readTorqueCsv(f.torque_csv, curve_theta, curve_tau);
  const std::vector<ZeroTorqueZone> zones =
      f.torque_csv.empty() ? std::vector<ZeroTorqueZone>{}
                           : findZeroTorqueZones(d, curve_theta, curve_tau, f.zero_tol_Nm);

  const RomMap map = calcRomMap(d, l, grid);
  const RomRanges r = calcRomRanges(d, l);
  const SafetyCheck safety = calcSafetyCheck(d, r);
  const MeasuredRomTable& hit = measuredRomHitPose();
  const MeasuredRom& m_sag = hit.rows[0];
  const MeasuredRom& m_hor = hit.rows[1];
  const bool covers_sag = r.valid && r.sagittal_max.angle_rad >= m_sag.with_rad;
  const bool covers_hor = r.valid && r.horizontalRange() >= m_hor.with_rad;

  // CSV: the envelope by default, the whole map with --csv-map (docs/decisions.md D-ROM-9).
  if (f.csv_map) {
    CsvTable t{
        {"theta_h_deg", "theta_s_deg", "free", "cell_code", "exo_h_deg", "exo_s_deg", "slip_mm"},
        std::vector<std::vector<double>>(7)};
    for (std::size_t ih = 0; ih < map.h_rad.size(); ++ih)
      for (std::size_t is = 0; is < map.s_rad.size(); ++is) {
        const std::size_t c = ih * map.s_rad.size() + is;
        t.columns[0].push_back(roundDeg(map.h_rad[ih]));
        t.columns[1].push_back(roundDeg(map.s_rad[is]));
        t.columns[2].push_back(map.cells[c] == RomCell::Free ? 1.0 : 0.0);
        t.columns[3].push_back(static_cast<double>(map.cells[c]));
        t.columns[4].push_back(radToDeg(map.exo_h_rad[c]));
        t.columns[5].push_back(radToDeg(map.exo_s_rad[c]));
        t.columns[6].push_back(map.slip_m[c] * 1e3);
      }
    writeCsvIfAsked(f.out, t);
  } else {
    writeCsvIfAsked(f.out, makeRomEnvelopeTable(map));
  }
  if (startPlot(f.plot)) {  // the range-of-motion view's plot
    widgets::CurvePlot plot;
    widgets::setupRomPlot(plot);
    widgets::showRom(plot, map, safety);
    writePlot(f.plot, plot, f.out.json);
  }

  if (f.out.json) {
    nlohmann::json j;
    j["command"] = "rom";
    for (std::size_t i = 0; i < dm.size(); ++i)
      j["inputs"][displayKey(dm[i])] = f.design_display[i];
    for (std::size_t i = 0; i < lm.size(); ++i)
      j["inputs"][displayKey(lm[i])] = f.limits_display[i];
    j["inputs"]["step_deg"] = f.step_deg;
    j["inputs"]["torque_csv"] =
        f.torque_csv.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.torque_csv);
    j["inputs"]["zero_tol_Nm"] = f.zero_tol_Nm;
    j["inputs"]["csv_map"] = f.csv_map;
    auto end = [](const RangeEnd& e) {
      return nlohmann::json{{"angle_deg", radToDeg(e.angle_rad)},
                            {"limited_by", toString(e.limited_by)}};
    };
    j["simulated"] = {{"valid", r.valid},
                      {"sagittal_max", end(r.sagittal_max)},
                      {"sagittal_min", end(r.sagittal_min)},
                      {"horizontal_max", end(r.horizontal_max)},
                      {"horizontal_min", end(r.horizontal_min)},
                      {"horizontal_range_deg", radToDeg(r.horizontalRange())},
                      {"free_fraction", map.free_fraction},
                      {"max_abs_slip_mm", map.max_abs_slip_free_m * 1e3}};
    auto cmp = [](const MeasuredRom& m, double sim, bool covers) {
      return nlohmann::json{{"key", m.key},
                            {"simulated_deg", radToDeg(sim)},
                            {"measured_with_device_deg", radToDeg(m.with_rad)},
                            {"measured_with_device_sd_deg", radToDeg(m.with_sd_rad)},
                            {"measured_without_device_deg", radToDeg(m.without_rad)},
                            {"measured_without_device_sd_deg", radToDeg(m.without_sd_rad)},
                            {"covers", covers}};
    };
    j["comparison"] = {cmp(m_sag, r.sagittal_max.angle_rad, covers_sag),
                       cmp(m_hor, r.horizontalRange(), covers_hor)};
    j["safety"] = {{"exo_limit_deg", radToDeg(safety.exo_limit_rad)},
                   {"wearer_limit_deg", radToDeg(safety.wearer_limit_rad)},
                   {"sagittal_max_within_deg", radToDeg(safety.sagittal_max_within_rad)},
                   {"limits_rom", safety.limits_rom}};
    if (f.torque_csv.empty()) {
      j["zero_torque_zones"] = nullptr;
    } else {
      j["zero_torque_zones"] = nlohmann::json::array();
      for (const auto& z : zones)
        j["zero_torque_zones"].push_back({{"exo_from_deg", radToDeg(z.exo_from_rad)},
                                          {"exo_to_deg", radToDeg(z.exo_to_rad)},
                                          {"wearer_from_deg", radToDeg(z.wearer_from_rad)},
                                          {"wearer_to_deg", radToDeg(z.wearer_to_rad)}});
    }
    j["measured"] = nlohmann::json::array();
    for (const MeasuredRomTable* t : measuredRomTables()) {
      nlohmann::json rows = nlohmann::json::array();
      for (const auto& m : t->rows)
        rows.push_back({{"key", m.key},
                        {"label", m.label},
                        {"without_deg", radToDeg(m.without_rad)},
                        {"without_sd_deg", radToDeg(m.without_sd_rad)},
                        {"with_deg", radToDeg(m.with_rad)},
                        {"with_sd_deg", radToDeg(m.with_sd_rad)}});
      j["measured"].push_back({{"id", t->id},
                               {"device", t->device},
                               {"source", t->source},
                               {"method", t->method},
                               {"rows", rows}});
    }
    j["grid"] = {{"theta_h_min_deg", radToDeg(grid.h_min_rad)},
                 {"theta_h_max_deg", radToDeg(grid.h_max_rad)},
                 {"theta_s_min_deg", radToDeg(grid.s_min_rad)},
                 {"theta_s_max_deg", radToDeg(grid.s_max_rad)},
                 {"step_deg", f.step_deg},
                 {"count_h", grid.countH()},
                 {"count_s", grid.countS()}};
    nlohmann::json env_h = nlohmann::json::array(), env_s = nlohmann::json::array();
    for (std::size_t ih = 0; ih < map.h_rad.size(); ++ih) {
      env_h.push_back(roundDeg(map.h_rad[ih]));
      env_s.push_back(map.envelope_valid[ih] ? nlohmann::json(roundDeg(map.envelope_s_rad[ih]))
                                             : nlohmann::json(nullptr));
    }
    j["envelope"] = {{"theta_h_deg", env_h}, {"theta_s_max_deg", env_s}};
    printJson(j);
    return;
  }

  std::printf(
      "ROM check (seed 001 kinematics): phi %s deg, d_v %s mm, d_b %s mm, D_user %s mm, "
      "D_exo %s mm, arm clearance %s mm\n",
      formatNumber(f.design_display[0]).c_str(), formatNumber(f.design_display[1]).c_str(),
      formatNumber(f.design_display[2]).c_str(), formatNumber(f.design_display[3]).c_str(),
      formatNumber(f.design_display[4]).c_str(), formatNumber(f.design_display[5]).c_str());
  std::printf("Exoskeleton stops: horizontal %s..%s deg, sagittal %s..%s deg\n\n",
              formatNumber(f.limits_display[0]).c_str(), formatNumber(f.limits_display[1]).c_str(),
              formatNumber(f.limits_display[2]).c_str(), formatNumber(f.limits_display[3]).c_str());
  if (!r.valid) {
    std::printf("The arm forward and horizontal (theta_h 0, theta_s 90 deg) collides: no ROM.\n");
  }
  std::printf("%-26s %10s   %-36s %s\n", "", "simulated", "measured with / without device",
              "covers");
  std::printf("%-26s %6.1f deg   %6.2f +- %.2f / %6.2f +- %.2f deg %6s\n",
              "Sagittal flexion maximum", radToDeg(r.sagittal_max.angle_rad),
              radToDeg(m_sag.with_rad), radToDeg(m_sag.with_sd_rad), radToDeg(m_sag.without_rad),
              radToDeg(m_sag.without_sd_rad), covers_sag ? "yes" : "no");
  std::printf("%-26s %6.1f deg   %6.2f +- %.2f / %6.2f +- %.2f deg %6s\n", "Horizontal F/E span",
              radToDeg(r.horizontalRange()), radToDeg(m_hor.with_rad), radToDeg(m_hor.with_sd_rad),
              radToDeg(m_hor.without_rad), radToDeg(m_hor.without_sd_rad),
              covers_hor ? "yes" : "no");
  std::printf("(measured: %s)\n\n", hit.source.c_str());
  std::printf("Sagittal: flexion to %.1f deg (%s), extension to %.1f deg (%s)\n",
              radToDeg(r.sagittal_max.angle_rad), describe(r.sagittal_max.limited_by).c_str(),
              -radToDeg(r.sagittal_min.angle_rad), describe(r.sagittal_min.limited_by).c_str());
  std::printf("Horizontal (arm at 90 deg): %.1f deg inward (%s) to %.1f deg outward (%s)\n",
              -radToDeg(r.horizontal_min.angle_rad), describe(r.horizontal_min.limited_by).c_str(),
              radToDeg(r.horizontal_max.angle_rad), describe(r.horizontal_max.limited_by).c_str());
  std::printf("Map %d x %d at %s deg: %.1f %% of poses free; largest sleeve slip %.1f mm\n",
              grid.countH(), grid.countS(), formatNumber(f.step_deg).c_str(),
              100.0 * map.free_fraction, map.max_abs_slip_free_m * 1e3);
  std::printf(
      "Safety limit: exoskeleton %.0f deg = wearer %.1f deg; %s\n", radToDeg(safety.exo_limit_rad),
      radToDeg(safety.wearer_limit_rad),
      safety.limits_rom ? "it cuts the simulated ROM" : "it does not cut the simulated ROM");
  if (!f.torque_csv.empty()) {
    if (zones.empty()) std::printf("Zero torque: nowhere on the curve\n");
    for (const auto& z : zones)
      std::printf("Zero torque: exoskeleton %.1f..%.1f deg = wearer %.1f..%.1f deg\n",
                  radToDeg(z.exo_from_rad), radToDeg(z.exo_to_rad), radToDeg(z.wearer_from_rad),
                  radToDeg(z.wearer_to_rad));
  }
  std::printf("\nEnvelope max theta_s,user (deg) by theta_h,user (deg):\n");
  for (std::size_t ih = 0; ih < map.h_rad.size(); ++ih) {
    const double h = roundDeg(map.h_rad[ih]);
    if (std::fmod(std::abs(h) + 1e-9, 15.0) > 1e-6 && ih + 1 != map.h_rad.size()) continue;
    if (map.envelope_valid[ih])
      std::printf("  %7.1f  %6.1f\n", h, radToDeg(map.envelope_s_rad[ih]));
    else
      std::printf("  %7.1f  none\n", h);
  }
  const MeasuredRomTable& bc = measuredRomBowdenCable();
  std::printf("\nMeasured ROM, %s\n(%s), without / with device:\n", bc.device.c_str(),
              bc.source.c_str());
  for (const auto& m : bc.rows)
    std::printf("  %-18s %6.2f +- %.2f / %6.2f +- %.2f deg\n", m.label.c_str(),
                radToDeg(m.without_rad), radToDeg(m.without_sd_rad), radToDeg(m.with_rad),
                radToDeg(m.with_sd_rad));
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
