// The parameter list, JSON and text of `exostudio-cli preview` (preview_output.hpp).

#include "preview_output.hpp"

#include <cstdio>
#include <iostream>

#include "exo/common/format.hpp"
#include "exo/common/units.hpp"

namespace exo::cli {
namespace {

using namespace exo::control;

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

nlohmann::json previewInputsJson(const PreviewFlags& f, const PreviewSetup& s,
                                 const PreviewResult& r) {
  nlohmann::json in = wearerInputsJson(s.in.wearer.spec);
  in["source"] = s.source;
  in["initial_mode"] = s.in.initial_mode;
  in["duration_s"] = r.duration_s;
  in["output_hz"] = s.in.output_Hz;
  nlohmann::json sw = nlohmann::json::array();
  for (const auto& e : s.in.switches) sw.push_back({{"time_s", e.time_s}, {"mode", e.mode}});
  in["switches"] = sw;
  in["set"] = f.sets;
  in["preset"] = f.preset;
  in["elbow_deg"] = f.arm.elbow_deg;
  in["tool_kg"] = f.arm.tool_kg;
  in["part"] = f.arm.parts.specs;
  return in;
}

// The level table the run ended with (or latched): encoder targets by core/torque's
// calcEncoderCounts, the device's level table.
nlohmann::json previewLevelsJson(const PreviewResult& r, const MotorisedAssistModel& mechanism) {
  const ModeTravelTable& L = r.task_levels ? *r.task_levels : r.levels;
  nlohmann::json lv = nlohmann::json::array();
  for (std::size_t i = 0; i < 3; ++i)
    lv.push_back({{"level", i + 1},
                  {"nut_travel_mm", L.travel_m[i] * 1e3},
                  {"peak_torque_Nm", L.torque_Nm[i]},
                  {"motor_target_counts", torque::calcEncoderCounts(L.travel_m[i])}});
  const double rod = mechanism.calcRodNutTravel(L.beta_rad);
  return {{"when", r.task_levels ? "ratchet latched" : "end of run"},
          {"beta_deg", radToDeg(L.beta_rad)},
          {"pata_deg", radToDeg(L.pata_rad)},
          {"slack_limit_nut_mm", L.taut_m * 1e3},
          {"free_nut_mm", L.free_m * 1e3},
          {"free_motor_target_counts", torque::calcEncoderCounts(L.free_m)},
          {"rod_push_nut_mm", rod * 1e3},
          {"rod_push_motor_target_counts", torque::calcEncoderCounts(rod)},
          {"table", lv}};
}

// The energy ledger and the shoulder effort of a run.
void addPreviewEnergyJson(nlohmann::json& j, const PreviewResult& r) {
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
}

nlohmann::json previewPaperJson(const PaperComparison& c) {
  const Seed002Figures& fig = seed002Figures();
  auto ifSteps = [&c](double v) {
    return c.level_steps ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  return {{"level_steps", c.level_steps},
          {"level_step_mm", ifSteps(c.mean_step_m * 1e3)},
          {"level_step_paper_mm", fig.step_m * 1e3},
          {"level_step_time_s", ifSteps(c.mean_step_time_s)},
          {"level_step_energy_J", ifSteps(c.mean_step_energy_J)},
          {"level_step_power_W", ifSteps(c.mean_step_power_W)},
          {"level_step_power_paper_W", fig.step_power_W},
          {"command_latency_s", c.latency_s},
          {"response_paper_s", fig.response_s},
          {"response_paper_sd_s", fig.response_sd_s},
          {"battery_life_paper_method_h", ifSteps(c.paper_style_life_h)},
          {"battery_life_paper_h", fig.battery_life_h}};
}

// The run, the wearer, the mechanism, the effort, the capture, the levels and the transitions.
void printPreviewRun(const PreviewSetup& s, const MotorisedAssistModel& mechanism,
                     const PreviewResult& r) {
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
}

// The run beside seed 002's figures, then the energy balance, the log and the warnings.
void printPreviewPaper(const PreviewSetup& s, const PreviewResult& r, const PaperComparison& c) {
  const Seed002Figures& fig = seed002Figures();
  const DriveParams& d = s.in.drive;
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

}  // namespace

nlohmann::json previewParamsJson(const PreviewSetup& s) {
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

void printPreviewParams(const nlohmann::json& p) {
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
}

nlohmann::json previewJson(const PreviewFlags& f, const PreviewSetup& s,
                           const MotorisedAssistModel& mechanism, const PreviewOutcome& outcome) {
  const PreviewResult& r = *outcome.result;
  nlohmann::json j;
  j["command"] = "preview";
  j["inputs"] = previewInputsJson(f, s, r);
  j["mechanism"] = {
      {"id", mechanism.id()}, {"title", mechanism.title()}, {"preset", s.preset_origin}};
  j["parameters"] = previewParamsJson(s);
  j["target_torque_Nm"] = r.target_torque_Nm;
  j["captured_pata_deg"] = r.captured_pata_rad ? nlohmann::json(radToDeg(*r.captured_pata_rad))
                                               : nlohmann::json(nullptr);
  j["capture_time_s"] =
      r.capture_time_s ? nlohmann::json(*r.capture_time_s) : nlohmann::json(nullptr);
  j["levels"] = previewLevelsJson(r, mechanism);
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
  addPreviewEnergyJson(j, r);
  j["peak_current_A"] = r.peak_current_A;
  j["mean_battery_power_W"] = r.mean_battery_W;
  j["battery_life_h"] = r.battery_life_h;
  j["paper"] = previewPaperJson(outcome.paper);
  j["log"] = r.log;
  j["warnings"] = s.in.arm.warnings;  // the trajectory file's, then the run's
  for (const auto& w : r.warnings) j["warnings"].push_back(w);
  return j;
}

void printPreviewText(const PreviewSetup& s, const MotorisedAssistModel& mechanism,
                      const PreviewOutcome& outcome) {
  printPreviewRun(s, mechanism, *outcome.result);
  printPreviewPaper(s, *outcome.result, outcome.paper);
}

}  // namespace exo::cli
