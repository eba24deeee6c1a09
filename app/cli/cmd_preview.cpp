// exostudio-cli preview: the semi-active device's controller over a scripted or recorded arm
// trajectory and switch presses (SPEC 6; core/control), with the summary beside seed 002.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/asset_dir.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/parse_number.hpp"
#include "exo/common/units.hpp"
#include "exo/control/motorised_assist_model.hpp"
#include "exo/control/preview.hpp"
#include "exo/control/preview_policy.hpp"
#include "exo/control/preview_setup.hpp"
#include "exo/torque/for_wearer.hpp"
#include "exo/torque/preset.hpp"
#include "exo/widgets/controller_plots.hpp"
#include "number_flags.hpp"
#include "output.hpp"
#include "part_flags.hpp"
#include "plot_flags.hpp"
#include "wearer_flags.hpp"

namespace exo::cli {
namespace {

using namespace exo::control;

struct PreviewFlags {
  WearerFlags wearer;
  ArmLoadFlags arm;
  std::string trajectory;
  std::string script;
  std::string preset = kDefaultMotorisedPreset;
  std::vector<std::string> switches;
  std::vector<std::string> sets;
  std::optional<int> initial_mode;
  std::optional<double> duration_s;
  std::optional<double> bandwidth_Hz;
  double output_Hz = 50.0;
  bool list_params = false;
  OutputFlags out;
  PlotFlags plot;
};

struct Setup {
  PreviewInputs in;
  torque::MotorisedMechanism mech;
  torque::ParamValues mech_params;  // the preset's, edited by --set; tau_low from the wearer
  std::string preset_origin;
  std::string source;  // "script paper" or the file
  std::string description;
};

// The metadata of a --set key: the drive, loop, mode or mechanism table's entry, or nullptr.
const ParamMeta* findSetParam(const Setup& s, const std::string& key) {
  for (const auto* metas : {&driveParams(), &loopParams(), &modeParams(), &s.mech.params()})
    if (const ParamMeta* m = findParam(*metas, key)) return m;
  return nullptr;
}

void applySet(Setup& s, const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("set", "--set \"" + kv +
                                "\" is not accepted: expected KEY=VALUE (SI units); "
                                "see --list-params");
  const std::string key = kv.substr(0, eq);
  const ParamMeta* meta = findSetParam(s, key);
  if (!meta)
    throw InputError("set",
                     "--set " + key + " is not accepted: no such parameter; see --list-params");
  // SI, as the keys say (battery_energy_J, rotor_inertia_kgm2): the range is stated in SI too
  // (D-BAD-CLI-3).
  const double v = parseNumberIn("--set " + key, kv.substr(eq + 1), siRangeOf(*meta));
  if (setDriveParam(s.in.drive, key, v) || setLoopParam(s.in.loop, key, v) ||
      setModeParam(s.in.modes, key, v))
    return;
  if (findParam(s.mech.params(), key)) {
    // The torque model's own parameters; beta, level and tau_low are the controller's outputs.
    if (key == "beta" || key == "level" || key == "tau_low")
      throw InputError("set", "--set " + key +
                                  " is not accepted: the controller sets it (beta by the "
                                  "PATA capture, level by the switch, tau_low from the wearer)");
    s.mech_params = torque::setParam(s.mech, s.mech_params, key, v);
    return;
  }
  throw InputError("set",
                   "--set " + key + " is not accepted: no such parameter; see --list-params");
}

// Every parameter with its value, range and source (the ParamMeta tables of core/control).
nlohmann::json paramsJson(const Setup& s) {
  nlohmann::json j;
  auto block = [&](const char* name, const std::vector<ParamMeta>& metas,
                   const std::vector<double>& vals) {
    nlohmann::json a = nlohmann::json::array();
    for (std::size_t i = 0; i < metas.size(); ++i) {
      const ParamMeta& m = metas[i];
      a.push_back({{"key", m.key},
                   {"label", m.label},
                   {"symbol", m.symbol},
                   {"si_unit", m.unit.si},
                   {"display_unit", m.unit.symbol},
                   {"value_si", vals[i]},
                   {"default_si", m.default_value},
                   {"min_si", m.min_value},
                   {"max_si", m.max_value},
                   {"source", m.description}});
    }
    j[name] = a;
  };
  block("drive", driveParams(), driveParamValues(s.in.drive));
  block("loop", loopParams(), loopParamValues(s.in.loop));
  block("modes", modeParams(), modeParamValues(s.in.modes));
  block("mechanism", s.mech.params(), s.mech_params);
  j["transmission"] = {
      {"screw_pitch_m", torque::kSpindlePitch_m},
      {"gear_ratio", torque::kGearRatio},
      {"encoder_counts_per_turn", torque::kEncoderLinesPerTurn * torque::kQuadrature},
      {"level_step_m", torque::kLevelStep_m},
      {"source", "core/torque motorised.hpp (seed 002: 1 mm pitch, 333:1, 1024 CPT x4)"}};
  return j;
}

Setup makeSetup(const PreviewFlags& f) {
  Setup s;
  s.in.wearer = f.wearer.given() ? makeWearerFromFlags(f.wearer) : makeWearer({1.75, 70.0});
  s.in.load = makeArmLoad(f.arm);                      // checked against the wearer by runPreview
  s.in.target.device_parts = s.in.load.device_masses;  // level 1 carries them too (D-PART-8)
  const torque::Preset preset = torque::findPreset(f.preset, defaultAssetSearchPath());
  if (preset.mechanism != "motorised")
    throw InputError("preset", "preset '" + f.preset + "' is a " + preset.mechanism +
                                   " mechanism; the controller preview needs a motorised one");
  s.mech_params = preset.params;
  s.mech_params = torque::motorisedSetForWearer(s.in.wearer, s.mech_params, s.in.target);
  s.preset_origin = preset.origin;
  if (!f.trajectory.empty() && !f.script.empty())
    throw InputError("trajectory", "give either --trajectory FILE or --script NAME, not both");
  if (!f.trajectory.empty()) {
    s.in.arm = loadTrajectoryCsv(f.trajectory);
    printInputWarnings(s.in.arm.warnings);
    s.source = f.trajectory;
    s.description = "recorded trajectory";
  } else {
    const Script sc = makeScript(f.script.empty() ? kDefaultScript : f.script);
    applyScript(sc, s.in);
    s.source = "script " + sc.name;
    s.description = sc.description;
  }
  if (!f.switches.empty()) {
    s.in.switches.clear();
    for (const auto& e : f.switches) s.in.switches.push_back(parseSwitchEvent(e));
  }
  if (f.initial_mode) s.in.initial_mode = *f.initial_mode;
  if (f.duration_s) s.in.duration_s = *f.duration_s;
  if (f.bandwidth_Hz) {
    const LoopParams d = designGains(s.in.drive, *f.bandwidth_Hz);
    s.in.loop.kp_A_per_rad = d.kp_A_per_rad;
    s.in.loop.ki_A_per_rad_s = d.ki_A_per_rad_s;
    s.in.loop.kd_A_s_per_rad = d.kd_A_s_per_rad;
  }
  for (const auto& kv : f.sets) applySet(s, kv);
  s.in.output_Hz = f.output_Hz;
  try {
    checkOutputRate(s.in.output_Hz, s.in.loop.rate_Hz);  // a rate the series really has (issue 9)
  } catch (const InputError& e) {
    throw InputError(e.field(), std::string("--output-hz: ") + e.what());
  }
  return s;
}

nlohmann::json transitionJson(const Transition& t) {
  return {{"kind", t.kind},
          {"from_mode", t.from_mode},
          {"to_mode", t.to_mode},
          {"start_s", t.start_s},
          {"command_s", t.command_s},
          {"from_nut_mm", t.from_m * 1e3},
          {"to_nut_mm", t.to_m * 1e3},
          {"profile_s", t.profile_s},
          {"reached", t.reached},
          {"ended", t.ended},
          {"reached_s", t.reached ? nlohmann::json(t.reached_s) : nlohmann::json(nullptr)},
          {"duration_s", t.reached ? nlohmann::json(t.duration_s) : nlohmann::json(nullptr)},
          {"settled_nut_mm",
           t.reached ? nlohmann::json(t.settled_travel_m * 1e3) : nlohmann::json(nullptr)},
          {"energy_J", t.energy_J},
          {"mean_power_W", t.reached ? nlohmann::json(t.mean_power_W) : nlohmann::json(nullptr)},
          {"peak_current_A", t.peak_current_A}};
}

void runPreviewCommand(const PreviewFlags& f) {
  checkFiles(withPlotOutput(csvOutput(f.out), f.plot),
             {{"--trajectory", f.trajectory}, {"--script", f.script}, {"--preset", f.preset}},
             f.out.json);
  Setup s = makeSetup(f);
  const MotorisedAssistModel mechanism(s.mech_params, s.in.wearer, s.in.target);  // D-CONTROL-1
  s.in.mechanism = &mechanism;
  if (f.list_params) {
    const nlohmann::json p = paramsJson(s);
    if (f.out.json) {
      printJson({{"command", "preview"}, {"parameters", p}});
      return;
    }
    for (const char* block : {"drive", "loop", "modes", "mechanism"}) {
      std::cout << block << ":\n";
      for (const auto& m : p[block])
        std::cout << "  " << m["key"].get<std::string>() << " = "
                  << formatNumber(m["value_si"].get<double>()) << " "
                  << m["si_unit"].get<std::string>() << "  ["
                  << formatNumber(m["min_si"].get<double>()) << ", "
                  << formatNumber(m["max_si"].get<double>()) << "]  "
                  << m["source"].get<std::string>() << "\n";
    }
    return;
  }
  // The studio's policy (preview_policy.hpp): checked tables, an unstable loop refused.
  const PreviewOutcome outcome = runCheckedPreview(s.in);
  if (!outcome.result) throw InputError("controller", outcome.error);
  const PreviewResult& r = *outcome.result;
  const PaperComparison& c = outcome.paper;
  const Seed002Figures& fig = seed002Figures();
  writeCsvIfAsked(f.out, makePreviewTable(r.series));
  if (startPlot(f.plot)) {  // the controller view's four plots
    widgets::ControllerPlots plots;
    plots.draw(r);
    writePlot(f.plot, plots, f.out.json);
  }
  const DriveParams& d = s.in.drive;
  if (f.out.json) {
    nlohmann::json j;
    j["command"] = "preview";
    j["inputs"] = wearerInputsJson(s.in.wearer.spec);
    j["inputs"]["source"] = s.source;
    j["inputs"]["initial_mode"] = s.in.initial_mode;
    j["inputs"]["duration_s"] = r.duration_s;
    j["inputs"]["output_hz"] = s.in.output_Hz;
    nlohmann::json sw = nlohmann::json::array();
    for (const auto& e : s.in.switches) sw.push_back({{"time_s", e.time_s}, {"mode", e.mode}});
    j["inputs"]["switches"] = sw;
    j["inputs"]["set"] = f.sets;
    j["inputs"]["preset"] = f.preset;
    j["inputs"]["elbow_deg"] = f.arm.elbow_deg;
    j["inputs"]["tool_kg"] = f.arm.tool_kg;
    j["inputs"]["part"] = f.arm.parts.specs;
    j["mechanism"] = {
        {"id", mechanism.id()}, {"title", mechanism.title()}, {"preset", s.preset_origin}};
    j["parameters"] = paramsJson(s);
    j["target_torque_Nm"] = r.target_torque_Nm;
    j["captured_pata_deg"] = r.captured_pata_rad ? nlohmann::json(radToDeg(*r.captured_pata_rad))
                                                 : nlohmann::json(nullptr);
    j["capture_time_s"] =
        r.capture_time_s ? nlohmann::json(*r.capture_time_s) : nlohmann::json(nullptr);
    const ModeTravelTable& L = r.task_levels ? *r.task_levels : r.levels;
    // Encoder targets by core/torque's calcEncoderCounts: the device's level table.
    nlohmann::json lv = nlohmann::json::array();
    for (std::size_t i = 0; i < 3; ++i)
      lv.push_back({{"level", i + 1},
                    {"nut_travel_mm", L.travel_m[i] * 1e3},
                    {"peak_torque_Nm", L.torque_Nm[i]},
                    {"motor_target_counts", torque::calcEncoderCounts(L.travel_m[i])}});
    const double rod = mechanism.calcRodNutTravel(L.beta_rad);
    j["levels"] = {{"when", r.task_levels ? "ratchet latched" : "end of run"},
                   {"beta_deg", radToDeg(L.beta_rad)},
                   {"pata_deg", radToDeg(L.pata_rad)},
                   {"slack_limit_nut_mm", L.taut_m * 1e3},
                   {"free_nut_mm", L.free_m * 1e3},
                   {"free_motor_target_counts", torque::calcEncoderCounts(L.free_m)},
                   {"rod_push_nut_mm", rod * 1e3},
                   {"rod_push_motor_target_counts", torque::calcEncoderCounts(rod)},
                   {"table", lv}};
    nlohmann::json tr = nlohmann::json::array();
    for (const auto& t : r.transitions) tr.push_back(transitionJson(t));
    j["transitions"] = tr;
    j["stability"] = {{"stable", r.stability.stable},
                      {"spectral_radius", r.stability.spectral_radius},
                      {"summary", r.stability.summary}};
    j["loop_failure"] = {{"failed", r.loop_failure.failed},
                         {"time_s", r.loop_failure.failed ? nlohmann::json(r.loop_failure.time_s)
                                                          : nlohmann::json(nullptr)},
                         {"reason", r.loop_failure.reason}};
    const EnergyLedger& e = r.energy;
    j["energy"] = {{"battery_J", e.battery_J},
                   {"electrical_J", e.electrical_J},
                   {"copper_J", e.copper_J},
                   {"motor_friction_J", e.motor_friction_J},
                   {"transmission_J", e.transmission_J},
                   {"driver_J", e.driver_J},
                   {"wire_work_J", e.wire_work_J},
                   {"kinetic_J", r.kinetic_J},
                   {"balance_residual_J", r.balance_residual_J}};
    const ShoulderEffort& ef = r.effort;
    j["shoulder_effort"] = {{"arm_inertia_kgm2", ef.arm_inertia_kgm2},
                            {"acceleration_window_s", 2.0 * kArmAccelerationWindow_s},
                            {"rms_Nm", ef.rms_Nm},
                            {"peak_Nm", ef.peak_Nm},
                            {"unassisted_rms_Nm", ef.unassisted_rms_Nm},
                            {"unassisted_peak_Nm", ef.unassisted_peak_Nm},
                            {"peak_inertial_Nm", ef.peak_inertial_Nm},
                            {"relief", ef.relief()}};
    j["peak_current_A"] = r.peak_current_A;
    j["mean_battery_power_W"] = r.mean_battery_W;
    j["battery_life_h"] = r.battery_life_h;
    j["paper"] = {{"level_steps", c.level_steps},
                  {"level_step_mm",
                   c.level_steps ? nlohmann::json(c.mean_step_m * 1e3) : nlohmann::json(nullptr)},
                  {"level_step_paper_mm", fig.step_m * 1e3},
                  {"level_step_time_s",
                   c.level_steps ? nlohmann::json(c.mean_step_time_s) : nlohmann::json(nullptr)},
                  {"level_step_energy_J",
                   c.level_steps ? nlohmann::json(c.mean_step_energy_J) : nlohmann::json(nullptr)},
                  {"level_step_power_W",
                   c.level_steps ? nlohmann::json(c.mean_step_power_W) : nlohmann::json(nullptr)},
                  {"level_step_power_paper_W", fig.step_power_W},
                  {"command_latency_s", c.latency_s},
                  {"response_paper_s", fig.response_s},
                  {"response_paper_sd_s", fig.response_sd_s},
                  {"battery_life_paper_method_h",
                   c.level_steps ? nlohmann::json(c.paper_style_life_h) : nlohmann::json(nullptr)},
                  {"battery_life_paper_h", fig.battery_life_h}};
    j["log"] = r.log;
    j["warnings"] = s.in.arm.warnings;  // the trajectory file's, then the run's
    for (const auto& w : r.warnings) j["warnings"].push_back(w);
    printJson(j);
    return;
  }
  const WearerSpec& w = s.in.wearer.spec;
  std::printf("Controller preview: %s, %.1f s (%s)\n", s.source.c_str(), r.duration_s,
              s.description.c_str());
  std::printf("Wearer %s m, %s kg: low level tau_d = %.2f N m (50 %% of tau_load(90 deg))\n",
              formatNumber(w.height_m).c_str(), formatNumber(w.mass_kg).c_str(),
              r.target_torque_Nm);
  std::printf("Mechanism: %s (%s)\n", mechanism.title().c_str(), s.preset_origin.c_str());
  std::printf("Position loop %.0f Hz: %s\n", s.in.loop.rate_Hz, r.stability.summary.c_str());
  const ShoulderEffort& ef = r.effort;
  std::printf(
      "Shoulder effort (load + inertia %.4f kg m^2 x acceleration - assist): rms %.2f N m, peak "
      "%.2f N m; without the device rms %.2f N m, peak %.2f N m (the device takes %.0f %%)\n",
      ef.arm_inertia_kgm2, ef.rms_Nm, ef.peak_Nm, ef.unassisted_rms_Nm, ef.unassisted_peak_Nm,
      100.0 * ef.relief());
  if (r.captured_pata_rad)
    std::printf("Captured PATA: %.1f deg at %.2f s\n", radToDeg(*r.captured_pata_rad),
                *r.capture_time_s);
  else
    std::printf("Captured PATA: none (mode -1 not used, or no held window in it)\n");
  const ModeTravelTable& L = r.task_levels ? *r.task_levels : r.levels;
  std::printf("Levels at beta %.1f deg (PATA %.1f deg): rod push %.2f mm, free %.2f mm",
              radToDeg(L.beta_rad), radToDeg(L.pata_rad),
              mechanism.calcRodNutTravel(L.beta_rad) * 1e3, L.free_m * 1e3);
  for (std::size_t i = 0; i < 3; ++i)
    std::printf(", %zu: %.2f mm %.2f N m", i + 1, L.travel_m[i] * 1e3, L.torque_Nm[i]);
  std::printf("\n\nTransitions\n%8s %-9s %7s %10s %9s %9s %8s %8s  %s\n", "press_s", "kind",
              "modes", "travel_mm", "time_s", "energy_J", "power_W", "peak_A", "result");
  for (const auto& t : r.transitions) {
    const std::string modes = std::to_string(t.from_mode) + ">" + std::to_string(t.to_mode);
    std::printf("%8.2f %-9s %7s %10.3f %9s %9.2f %8s %8.3f  %s\n", t.start_s, t.kind.c_str(),
                modes.c_str(), (t.to_m - t.from_m) * 1e3,
                t.reached ? formatFixed(t.duration_s, 2).c_str() : "-", t.energy_J,
                t.reached ? formatFixed(t.mean_power_W, 3).c_str() : "-", t.peak_current_A,
                t.ended.c_str());
  }
  std::printf("\nBeside seed 002\n");
  if (c.level_steps > 0) {
    std::printf("  level step travel      %8.4f mm   paper %.3f +- %.3f mm for a 6 mm command\n",
                c.mean_step_m * 1e3, fig.step_m * 1e3, fig.step_sd_m * 1e3);
    std::printf(
        "  level step, press to settled %6.2f s  paper: not reported (its 74 ms is the command "
        "latency)\n",
        c.mean_step_time_s);
    std::printf("  energy per level step  %8.2f J    mean power %.2f W   paper: %.1f W\n",
                c.mean_step_energy_J, c.mean_step_power_W, fig.step_power_W);
    std::printf(
        "  battery life, paper's method (pack / (%g x step power)) %.1f h   paper ~%.0f h\n",
        d.motors, c.paper_style_life_h, fig.battery_life_h);
  } else {
    std::printf(
        "  no settled level step (1>2 or 2>3) in this run (paper: 1.2 W per level transition)\n");
  }
  std::printf(
      "  command latency        %8.0f ms   paper %.2f +- %.2f ms (parameter, taken from the "
      "paper)\n",
      c.latency_s * 1e3, fig.response_s * 1e3, fig.response_sd_s * 1e3);
  std::printf(
      "  battery life over this run repeated %.1f h (%.3f W per motor, %g motors, %.1f Wh)\n",
      r.battery_life_h, r.mean_battery_W, d.motors, d.battery_energy_J / 3600.0);
  std::printf(
      "\nPeak current %.3f A; battery energy %.2f J = copper %.2f + motor friction %.2f + "
      "transmission %.2f "
      "+ driver %.2f + wire work %.2f + kinetic %.2g (residual %.2g J)\n",
      r.peak_current_A, r.energy.battery_J, r.energy.copper_J, r.energy.motor_friction_J,
      r.energy.transmission_J, r.energy.driver_J, r.energy.wire_work_J, r.kinetic_J,
      r.balance_residual_J);
  for (const auto& l : r.log) std::cout << "  " << l << '\n';
  for (const auto& wn : r.warnings) std::cout << "warning: " << wn << '\n';
}

void registerPreview(CLI::App& app) {
  static PreviewFlags flags;
  auto* cmd = app.add_subcommand(
      "preview",
      "Semi-active controller preview: mode switch, PATA capture, motor loop, energy (seed 002)");
  addWearerFlags(cmd, flags.wearer, false);
  addArmLoadFlags(cmd, flags.arm, "Elbow flexion of the arm in the shoulder effort (deg)");
  cmd->add_option("--trajectory", flags.trajectory,
                  "Arm angle CSV with columns time_s, shoulder_deg")
      ->type_name("FILE.csv");
  cmd->add_option("--script", flags.script, "Built-in scenario: paper (default), levels, free")
      ->type_name("NAME");
  cmd->add_option("--preset", flags.preset, "Motorised mechanism preset (name or .json path)")
      ->capture_default_str();
  cmd->add_option("--switch", flags.switches,
                  "Switch press T=MODE (s, -1..3); repeatable; replaces the script's")
      ->type_name("T=MODE");
  addIntegerOption(cmd, "--initial-mode", flags.initial_mode, {"Initial mode", 0, 3, "", ""},
                   "Mode the nut starts in at rest");
  addNumberOption(cmd, "--duration", flags.duration_s,
                  {"Run duration", kPreviewDurationMin_s, kPreviewDurationMax_s, "s", ""},
                  "Run length (s); default the script's or the trajectory's");
  // No metadata: the bandwidth's range is stated here once (D-BAD-CLI-2).
  addNumberOption(cmd, "--bandwidth", flags.bandwidth_Hz, {"Loop bandwidth", 0.1, 1000.0, "Hz", ""},
                  "Re-design the PID for this bandwidth (Hz)");
  cmd->add_option("--set", flags.sets,
                  "Parameter KEY=VALUE in SI units (the key's unit, e.g. k=24000 N/m); "
                  "repeatable; the range in messages is SI too; see --list-params")
      ->type_name("KEY=VALUE");
  const ParamMeta& rate = *findParam(loopParams(), "rate_Hz");
  addNumberOption(
      cmd, "--output-hz", flags.output_Hz,
      {"Output rate", 0.1, rate.max_value, "Hz", " (and the loop rate divided by a whole number)"},
      "Time-series rate (Hz)");
  cmd->add_flag("--list-params", flags.list_params,
                "List every parameter with its value, range and source");
  addOutputFlags(cmd, flags.out);
  addPlotFlags(cmd, flags.plot);
  cmd->callback([] { runPreviewCommand(flags); });
}

}  // namespace
EXO_CLI_COMMAND(preview, registerPreview);
}  // namespace exo::cli
