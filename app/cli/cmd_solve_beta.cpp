// exostudio-cli solve-beta: the pulley angle beta that puts the PATA at a task angle (seed 001
// Fig. 8; the semi-active device does the same in mode -1, seed 002).

#include <cmath>
#include <iostream>

#include "command.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/mechanism_info.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley_beta.hpp"
#include "exo/torque/pulley_geometry.hpp"
#include "number_flags.hpp"
#include "output.hpp"
#include "preset_flags.hpp"
#include "wearer_flags.hpp"

namespace exo::cli {
namespace {

struct SolveBetaFlags {
  double task_deg = 0.0;
  std::string preset = "pulley_hit_pose";
  WearerFlags wearer;
  OutputFlags out;
};

void runSolveBeta(const SolveBetaFlags& f) {
  checkFiles(csvOutput(f.out), {{"--preset", f.preset}}, f.out.json);
  std::optional<Wearer> wearer;
  if (f.wearer.given()) wearer = makeWearerFromFlags(f.wearer);
  const Configured rope =
      loadRopePreset(f.preset, wearer ? &*wearer : nullptr);  // tau_low follows the wearer
  const torque::Preset& preset = rope.preset;
  const auto& mech = rope.mech;
  const torque::BetaSolution s = torque::solveBetaForPata(*mech, rope.params, degToRad(f.task_deg));
  const bool motorised = torque::mechanismInfo(mech->id()).has_levels;  // a motor and its nut
  double d = 0.0, x_n = 0.0;
  long long counts = 0;
  if (motorised) {
    d = torque::calcPulleyTravel(rope.params[torque::motorised_param::kR2], s.beta_rad);
    x_n = torque::calcPataNutTravel(rope.params, s.beta_rad);
    counts = static_cast<long long>(torque::calcEncoderCounts(x_n));
  }
  if (f.out.json) {
    nlohmann::json j;
    j["command"] = "solve-beta";
    j["inputs"] = {{"task_deg", f.task_deg},
                   {"preset", f.preset},
                   {"wearer", wearer ? wearerInputsJson(wearer->spec) : nlohmann::json(nullptr)}};
    j["mechanism"] = mech->id();
    j["beta_deg"] = radToDeg(s.beta_rad);
    j["pata_deg"] = radToDeg(s.pata_rad);
    j["reachable_deg"] = {radToDeg(s.reach_lo_rad), radToDeg(s.reach_hi_rad)};
    j["rail_position_m"] = torque::calcRailPosition(rope.params[mech->indexOf("r2")], s.beta_rad);
    if (motorised) {
      j["pulley_travel_m"] = d;
      j["pata_nut_travel_m"] = x_n;
      j["pata_encoder_counts"] = counts;
    }
    printJson(j);
    return;
  }
  std::cout << preset.title << "\n"
            << "Task angle " << formatNumber(f.task_deg)
            << " deg: beta = " << formatFixed(radToDeg(s.beta_rad), 2) << " deg (PATA "
            << formatFixed(radToDeg(s.pata_rad), 2) << " deg; reachable "
            << formatFixed(radToDeg(s.reach_lo_rad), 1) << "-"
            << formatFixed(radToDeg(s.reach_hi_rad), 1) << " deg)\n";
  if (motorised)
    std::cout << "Pulley travel d = " << formatFixed(d * 1000.0, 2)
              << " mm, nut travel x_n = " << formatFixed(x_n * 1000.0, 2) << " mm (" << counts
              << " encoder counts)\n";
}

void registerSolveBeta(CLI::App& app) {
  static SolveBetaFlags flags;
  auto* cmd = app.add_subcommand("solve-beta", "Pulley angle beta for a target PATA (task angle)");
  addNumberOption(cmd, "--task-deg", flags.task_deg,
                  rangeOf(loadCaseParams()[load_case_param::kTaskAngle]),
                  "Task angle = target PATA (deg)")
      ->required();
  cmd->add_option("--preset", flags.preset,
                  "Rope-generator preset name or .json file (pulley_hit_pose, motorised_hit_sase)")
      ->capture_default_str();
  addWearerFlags(cmd, flags.wearer, false);
  cmd->add_flag("--json", flags.out.json, "Print one JSON object");
  cmd->callback([] { runSolveBeta(flags); });
}

}  // namespace
EXO_CLI_COMMAND(solve_beta, registerSolveBeta);
}  // namespace exo::cli
