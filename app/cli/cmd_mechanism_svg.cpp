// exostudio-cli mechanism-svg: a drawing of a rope generator at one arm angle (SPEC 4.2), made
// from the same geometry the torque is computed from.

#include <cmath>
#include <iostream>

#include "command.hpp"
#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/mechanism_svg.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley.hpp"
#include "number_flags.hpp"
#include "output.hpp"
#include "preset_flags.hpp"

namespace exo::cli {
namespace {

struct SvgFlags {
  std::string preset = "pulley_hit_pose";
  double angle_deg = 90.0;
  std::string output;
  OutputFlags out;
};

void runSvg(const SvgFlags& f) {
  checkFiles({{"-o", f.output}}, {{"--preset", f.preset}}, f.out.json);
  const Configured rope = loadRopePreset(f.preset);
  const torque::Preset& preset = rope.preset;
  const auto& mech = rope.mech;
  const torque::PulleyGeometry g = mech->id() == "motorised"
                                       ? torque::motorisedGeometryOf(preset.params)
                                       : torque::pulleyGeometryOf(preset.params);
  const double theta = degToRad(f.angle_deg);
  const torque::Curve c = mech->calcCurve(preset.params, {theta});
  if (!c.valid())
    throw InputError("preset", "preset " + f.preset + " is invalid: " + c.invalid_reason);
  const double k = preset.params[0];  // "k" is the first parameter of both rope generators
  torque::SvgCaption cap;
  cap.title = preset.title;
  cap.torque_Nm = c.torque_Nm[0];
  cap.extension_m = k > 0.0 ? std::sqrt(2.0 * c.energy_J[0] / k) : 0.0;
  cap.show_values = true;
  const std::string svg = torque::renderPulleySvg(g, theta, cap);
  writeOutput(f.output, svg);
  const torque::RopeState st = torque::calcRopeState(g, theta);
  if (f.out.json) {
    nlohmann::json j;
    j["command"] = "mechanism-svg";
    j["inputs"] = {{"preset", f.preset}, {"angle_deg", f.angle_deg}, {"output", f.output}};
    j["mechanism"] = mech->id();
    j["output"] = f.output;
    j["phase"] = st.on_bar ? 1 : 2;
    j["moment_arm_m"] = st.moment_arm_m;
    j["rope_length_m"] = st.length_m;
    j["extension_m"] = cap.extension_m;
    j["torque_Nm"] = cap.torque_Nm;
    j["bytes"] = svg.size();
    printJson(j);
    return;
  }
  std::cout << "Wrote " << f.output << ": " << preset.title << " at " << formatNumber(f.angle_deg)
            << " deg, phase " << (st.on_bar ? "I" : "II")
            << ", L_exo = " << formatFixed(st.moment_arm_m * 1000.0, 2)
            << " mm, tau = " << formatFixed(cap.torque_Nm, 2) << " N m\n";
}

void registerMechanismSvg(CLI::App& app) {
  static SvgFlags flags;
  auto* cmd = app.add_subcommand(
      "mechanism-svg", "SVG drawing of a rope generator (pulleys, bar, rope) at one arm angle");
  cmd->add_option("--preset", flags.preset,
                  "Rope-generator preset name or .json file (pulley_hit_pose, motorised_hit_sase)")
      ->capture_default_str();
  addNumberOption(cmd, "--angle-deg", flags.angle_deg, flexionRange("Arm angle"),
                  "Shoulder flexion (deg)");
  cmd->add_option("-o,--output", flags.output, "SVG file to write")->required();
  cmd->add_flag("--json", flags.out.json, "Print one JSON object");
  cmd->callback([] { runSvg(flags); });
}

}  // namespace
EXO_CLI_COMMAND(mechanism_svg, registerMechanismSvg);
}  // namespace exo::cli
