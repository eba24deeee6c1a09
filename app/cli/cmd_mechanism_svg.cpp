// exostudio-cli mechanism-svg: the drawing of a torque generator at one arm angle (SPEC 4), the
// same drawing description the studio's mechanism view paints (core/torque mechanism_drawing),
// for any preset with --set and the wearer flags like every preset command.

#include <cmath>
#include <iostream>

#include "command.hpp"
#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/mechanism_drawing.hpp"
#include "exo/torque/mechanism_svg.hpp"
#include "number_flags.hpp"
#include "output.hpp"
#include "preset_flags.hpp"
#include "wearer_flags.hpp"

namespace exo::cli {
namespace {

struct SvgFlags {
  PresetFlags preset{"pulley_hit_pose", {}};
  WearerFlags wearer;
  double angle_deg = 90.0;
  std::string output;
  OutputFlags out;
};

void runSvg(const SvgFlags& f) {
  checkFiles({{"-o", f.output}}, {{"--preset", f.preset.preset}}, f.out.json);
  std::optional<Wearer> wearer;
  if (f.wearer.given()) wearer = makeWearerFromFlags(f.wearer);
  const Configured c = configure(f.preset, wearer ? &*wearer : nullptr);  // tau_low follows
  const double theta = degToRad(f.angle_deg);
  const torque::MechanismDrawing d =
      torque::buildMechanismDrawing(*c.mech, c.params, theta, c.preset.title);
  if (!d.valid())
    throw InputError("params", "no drawing of " + c.preset.name + ": " + d.invalid_reason);
  const std::string svg = torque::renderDrawingSvg(d);
  writeOutput(f.output, svg);
  if (f.out.json) {
    nlohmann::json j;
    j["command"] = "mechanism-svg";
    j["inputs"] = presetInputsJson(f.preset, c);
    j["inputs"]["angle_deg"] = f.angle_deg;
    j["inputs"]["output"] = f.output;
    j["inputs"]["wearer"] = wearer ? wearerInputsJson(wearer->spec) : nlohmann::json(nullptr);
    j["mechanism"] = c.mech->id();
    j["params"] = paramsJson(*c.mech, c.params);
    j["output"] = f.output;
    j["phase"] = d.phase == 0 ? nlohmann::json(nullptr) : nlohmann::json(d.phase);
    j["state"] = d.state;
    j["force_arm_name"] = d.force_arm_name;
    j["force_arm_m"] = d.force_arm_m;
    if (d.force_arm_name == "L_exo") j["moment_arm_m"] = d.force_arm_m;
    j["extension_m"] = d.extension_m;
    j["torque_Nm"] = d.torque_Nm;
    j["caption"] = d.caption;
    j["shapes"] = d.shapes.size();
    j["bytes"] = svg.size();
    j["warnings"] = c.preset.warnings;
    printJson(j);
    return;
  }
  std::cout << "Wrote " << f.output << ": " << c.preset.title << " at " << formatNumber(f.angle_deg)
            << " deg, " << d.state << ", " << d.force_arm_name << " = "
            << formatFixed(d.force_arm_m * 1000.0, 2)
            << " mm, tau = " << formatFixed(d.torque_Nm, 2) << " N m\n";
  for (const auto& w : c.preset.warnings) std::cout << "warning: " << w << '\n';
}

void registerMechanismSvg(CLI::App& app) {
  static SvgFlags flags;
  auto* cmd = app.add_subcommand(
      "mechanism-svg",
      "SVG drawing of a torque generator at one arm angle: pulleys and rope, or cam and cables; "
      "the spring's extension and the force arm labelled");
  addPresetFlags(cmd, flags.preset);
  // The one preset command with a default preset, the drawing the docs show (D-MECHVIEW-4).
  cmd->get_option("--preset")->required(false)->capture_default_str();
  addWearerFlags(cmd, flags.wearer, false);
  addNumberOption(cmd, "--angle-deg", flags.angle_deg, flexionRange("Arm angle"),
                  "Shoulder flexion (deg)");
  cmd->add_option("-o,--output", flags.output, "SVG file to write ('-' for standard output)")
      ->required();
  cmd->add_flag("--json", flags.out.json, "Print one JSON object");
  cmd->callback([] { runSvg(flags); });
}

}  // namespace
EXO_CLI_COMMAND(mechanism_svg, registerMechanismSvg);
}  // namespace exo::cli
