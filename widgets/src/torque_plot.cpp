#include "exo/widgets/torque_plot.hpp"

#include <algorithm>

#include "exo/common/units.hpp"
#include "exo/torque/tables.hpp"

namespace exo::widgets {
namespace {
const QColor kBlue(0x1f, 0x77, 0xb4);
const QColor kOrange(0xff, 0x7f, 0x0e);
const QColor kRed(0xd6, 0x27, 0x28);
const QColor kGrey(0x55, 0x55, 0x55);

std::vector<double> toDegrees(const std::vector<double>& rad) {
  std::vector<double> deg(rad.size());
  std::transform(rad.begin(), rad.end(), deg.begin(), [](double r) { return radToDeg(r); });
  return deg;
}
}  // namespace

void showLoad(CurvePlot& plot, const project::LoadResult& load, double task_rad) {
  if (!load.error.empty() || load.torque_Nm.empty()) return;
  const std::vector<double> theta_deg = toDegrees(load.theta_rad);
  plot.setCurve("load", QObject::tr("Arm load"), theta_deg, load.torque_Nm, QPen(kBlue, 2.5));
  std::vector<double> half(load.torque_Nm.size());
  std::transform(load.torque_Nm.begin(), load.torque_Nm.end(), half.begin(),
                 [](double t) { return 0.5 * t; });
  plot.setCurve("load_half", QObject::tr("50 % of load"), theta_deg, half,
                QPen(kBlue, 1.5, Qt::DashLine));
  plot.setMarker("load_peak", QObject::tr("Peak load"), radToDeg(load.peak.angle_rad),
                 load.peak.torque_Nm, kBlue);
  plot.setMarker("target", QObject::tr("Device target"), 90.0, load.target_torque_Nm, kRed);
  // The task line spans the load's range; the y axis follows the curves, so it never widens it.
  const double top = *std::max_element(load.torque_Nm.begin(), load.torque_Nm.end());
  const double task_deg = radToDeg(task_rad);
  plot.setCurve("task", QObject::tr("Task %1°").arg(task_deg, 0, 'f', 0), {task_deg, task_deg},
                {0.0, top}, QPen(kGrey, 1.2, Qt::DotLine));
}

void showAssist(CurvePlot& plot, const project::MechanismResult& mech) {
  if (!mech.error.empty() || mech.torque_Nm.empty()) {
    plot.removeCurve("assist");
    plot.removeCurve("pata");
    return;
  }
  plot.setCurve("assist", QObject::tr("Assist"), toDegrees(mech.theta_rad), mech.torque_Nm,
                QPen(kOrange, 2.5));
  plot.setMarker("pata", QObject::tr("PATA"), radToDeg(mech.metrics.peak.angle_rad),
                 mech.metrics.peak.torque_Nm, kOrange);
}

std::optional<CsvTable> torqueViewTable(const project::LoadResult& load,
                                        const project::MechanismResult& mech) {
  if (!load.error.empty() || load.torque_Nm.empty()) return std::nullopt;
  if (!mech.error.empty() || mech.torque_Nm.size() != load.torque_Nm.size())
    return makeLoadTable(load.theta_rad, load.torque_Nm);
  const torque::Curve curve{mech.theta_rad, mech.torque_Nm, mech.energy_J, {}};
  return torque::makeCurveTable(curve, &load.torque_Nm);
}

}  // namespace exo::widgets
