// The fitting page on the document (fit_project.hpp).

#include "exo/fitting/fit_project.hpp"

#include "exo/project/edits.hpp"

namespace exo::fitting {

FitRequest requestOf(const project::Project& project, const FitRequest& measures) {
  FitRequest rq = measures;
  rq.wearer = project.wearer;
  rq.tool_mass_kg = project.task.tool_mass_kg;
  rq.task_rad = project.task.task_angle_rad;
  rq.target_with_tool = project.target_with_tool;
  rq.device_parts = project.task.device_masses;
  return rq;
}

project::Project withFit(project::Project project, const FitRequest& request, const DeviceFit* fit,
                         const torque::Preset* preset) {
  project.wearer.height_m = request.wearer.height_m;
  project.wearer.mass_kg = request.wearer.mass_kg;
  project.wearer.sex = request.wearer.sex;
  project.task.tool_mass_kg = request.tool_mass_kg;
  project.task.tool_distance_m.reset();  // the page's tool is held at the hand
  project.task.task_angle_rad = request.task_rad;
  project.target_with_tool = request.target_with_tool;
  if (fit && preset && fit->refusal.empty() && fit->preset == preset->name)
    project = project::withMechanism(std::move(project), *preset, fit->values);
  return project;
}

}  // namespace exo::fitting
