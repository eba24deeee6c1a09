#include "torque_view_plot.hpp"

#include "exo/common/check.hpp"
#include "exo/project/edits.hpp"
#include "exo/project/results.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/torque_plot.hpp"

namespace exo::cli {

void plotTorqueView(const PlotFlags& flags, const WearerSpec& wearer, const LoadCase& task,
                    const Configured* device, bool json) {
  project::Project project;
  project.wearer = wearer;
  project.task = task;
  std::vector<torque::Preset> presets;
  if (device) {
    presets.push_back(device->preset);
    project = project::withMechanism(project, device->preset, device->params);
  }
  project::Results results(&presets);
  results.update(project);
  if (!results.load().error.empty()) throw InputError("wearer", results.load().error);
  if (device && !results.mechanism().error.empty())
    throw InputError("params", results.mechanism().error);
  widgets::CurvePlot plot;
  widgets::showLoad(plot, results.load(), task.task_angle_rad);
  widgets::showAssist(plot, results.mechanism());
  writePlot(flags, plot, json);
}

}  // namespace exo::cli
