#include "exo/project/device_project.hpp"

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/control/controller_settings.hpp"
#include "exo/project/device_export.hpp"
#include "exo/project/results.hpp"
#include "exo/torque/motorised.hpp"

namespace exo::project {
namespace {
// Equal up to the file's 9 significant digits (D-CONFIG-2).
bool sameParts(const std::vector<config::PartRecord>& a, const std::vector<config::PartRecord>& b) {
  if (a.size() != b.size()) return false;
  const auto near = [](double x, double y) { return std::fabs(x - y) <= 1e-8 * std::fabs(y); };
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].segment != b[i].segment || !near(a[i].mass_kg, b[i].mass_kg) ||
        !near(a[i].com_m, b[i].com_m))
      return false;
  return true;
}
}  // namespace

Project projectFromDevice(const config::DeviceConfig& device, const Project& base) {
  Project p = base;
  p.wearer = device.wearer.spec;
  p.target_with_tool = device.wearer.target_tool_mass_kg.has_value();
  if (device.wearer.target_tool_mass_kg) p.task.tool_mass_kg = *device.wearer.target_tool_mass_kg;
  // The file's parts as point masses, unless the project's own parts are the same ones (a mesh
  // part keeps its mesh): the same target either way (D-PART-8).
  if (device.device.kind == config::DeviceKind::SemiActive &&
      !sameParts(config::partRecordsOf(base.task.device_masses), device.wearer.target_device_parts))
    p.task.device_masses = config::devicePartsOf(device.wearer.target_device_parts);
  const config::DeviceKind kind = device.device.kind;
  const std::string mechanism = mechanismForDeviceKind(kind);
  if (!p.mechanism || p.mechanism->id != mechanism)
    p.mechanism = ProjectMechanism{mechanism, defaultPresetName(kind), {}};
  auto& params = p.mechanism->params;
  if (kind == config::DeviceKind::SemiActive) {
    if (device.mechanism) {
      params["k"] = device.mechanism->spring_stiffness_N_per_m;
      params["l0"] = device.mechanism->wire_preload_m;
    }
    if (device.pata) {
      params["beta"] = device.pata->beta_rad;
      if (device.pata->task_angle_rad) p.task.task_angle_rad = *device.pata->task_angle_rad;
    }
  } else if (device.settings) {
    const config::PassiveSettings& s = *device.settings;
    params["k"] = s.spring_stiffness_N_per_m;
    if (kind == config::DeviceKind::PassivePulley) {
      params["li"] = s.pretension_m;
      if (s.pulley_hole_angle_rad) params["alpha"] = *s.pulley_hole_angle_rad;
      if (s.beta_rad) params["beta"] = *s.beta_rad;
    } else if (s.hinge_start_angle_rad) {
      params["alpha_0"] = *s.hinge_start_angle_rad;
    }
  }
  return p;
}

ExportRequest exportInputsOf(const Project& project, const torque::Preset& preset) {
  if (!project.mechanism)
    throw InputError("mechanism",
                     "the project has no installed torque generator; choose a preset in the "
                     "Torque generator panel");
  const auto kind = deviceKindForMechanism(preset.mechanism);
  if (!kind)
    throw InputError("mechanism",
                     "the " + preset.mechanism +
                         " generator has no device file; choose "
                         "motorised_hit_sase (semi-active), pulley_hit_pose or spring_cam");
  torque::Preset edited = preset;
  edited.params = mechanismValuesOf(project, preset);  // as the torque view shows them
  edited.origin = "project mechanism (" + preset.name + ")";
  ExportRequest out;
  out.inputs = exportInputsFromPreset(*kind, edited);
  out.wearer = makeWearer(project.wearer);
  if (*kind == config::DeviceKind::SemiActive) {
    out.inputs.controller = control::controllerSettingsFrom(project.controller);
    out.rail.beta_rad = edited.params[torque::motorised_param::kBeta];
    out.rail.task_rad = project.task.task_angle_rad;
    out.inputs.semi.target = assistTargetOf(project);
  }
  return out;
}

}  // namespace exo::project
