#include "exo/widgets/torque_plot.hpp"

#include "exo/widgets/plot_degrees.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/units.hpp"
#include "exo/torque/tables.hpp"

namespace exo::widgets {
namespace {
const QColor kBlue(0x1f, 0x77, 0xb4);
const QColor kOrange(0xff, 0x7f, 0x0e);
const QColor kRed(0xd6, 0x27, 0x28);
const QColor kGrey(0x55, 0x55, 0x55);
const QColor kBrown(0x8c, 0x56, 0x4b);
constexpr int kMaxLevels = 8;  ///< level curve ids that may be left from another mechanism

QString levelName(int level) {
  switch (level) {
    case 0:
      return QObject::tr("Free mode (level 0)");
    case 1:
      return QObject::tr("Level 1 (low)");
    case 2:
      return QObject::tr("Level 2 (medium)");
    case 3:
      return QObject::tr("Level 3 (high)");
    default:
      return QObject::tr("Level %1").arg(level);
  }
}

}  // namespace

void showLoad(CurvePlot& plot, const project::LoadResult& load, double task_rad) {
  if (!load.error.empty() || load.torque_Nm.empty()) return;
  const std::vector<double> theta_deg = toDegrees(load.theta_rad);
  plot.setCurve("load", QObject::tr("Arm load"), theta_deg, load.torque_Nm, QPen(kBlue, 2.5));
  plot.setCurve("load_half",
                QObject::tr("%1 of load").arg(QString::fromStdString(describeAssistShare())),
                theta_deg, load.share_Nm, QPen(kBlue, 1.5, Qt::DashLine));
  // Each marker its own shape, so the legend tells them apart (D-LIVE-4).
  plot.setMarker("load_peak", QObject::tr("Peak load"), radToDeg(load.peak.angle_rad),
                 load.peak.torque_Nm, kBlue, QScatterSeries::MarkerShapeCircle);
  plot.setMarker("target", QObject::tr("Device target"), radToDeg(load.target_angle_rad),
                 load.target_torque_Nm, kRed, QScatterSeries::MarkerShapeRectangle);
  // The task line spans the load's range; the y axis follows the curves, so it never widens it.
  const double top = *std::max_element(load.torque_Nm.begin(), load.torque_Nm.end());
  const double task_deg = radToDeg(task_rad);
  plot.setCurve("task", QObject::tr("Task %1°").arg(task_deg, 0, 'f', 0), {task_deg, task_deg},
                {0.0, top}, QPen(kGrey, 1.2, Qt::DotLine));
}

void showAssist(CurvePlot& plot, const project::MechanismResult& mech) {
  const bool valid = mech.error.empty() && !mech.torque_Nm.empty();
  const std::vector<double> theta_deg = toDegrees(mech.theta_rad);
  // The other levels first, so the chosen one is drawn over them.
  int chosen = -1;
  for (int level = 0; level < kMaxLevels; ++level) {
    const QString id = QString("level_%1").arg(level);
    const auto it =
        std::find_if(mech.levels.begin(), mech.levels.end(),
                     [level](const project::LevelCurve& c) { return c.level == level; });
    if (!valid || it == mech.levels.end() || it->torque_Nm.empty()) {
      plot.removeCurve(id);
      continue;
    }
    if (it->chosen) {
      chosen = level;  // the thick "assist" curve below
      plot.removeCurve(id);
      continue;
    }
    const Qt::PenStyle style = level == 0 ? Qt::DotLine : Qt::DashDotLine;
    plot.setCurve(id, levelName(level), theta_deg, it->torque_Nm,
                  QPen(level == 0 ? kGrey : kBrown.lighter(100 + 25 * level), 1.4, style));
  }
  if (!valid) {
    plot.removeCurve("assist");
    plot.removeCurve("pata");
    return;
  }
  const QString name =
      chosen >= 0 ? QObject::tr("Assist (level %1)").arg(chosen) : QObject::tr("Assist");
  plot.setCurve("assist", name, theta_deg, mech.torque_Nm, QPen(kOrange, 2.5));
  plot.setMarker("pata", QObject::tr("PATA"), radToDeg(mech.metrics.peak.angle_rad),
                 mech.metrics.peak.torque_Nm, kOrange, QScatterSeries::MarkerShapeTriangle);
}

std::function<QString(double)> torqueReadout(const CurvePlot& plot) {
  return [&plot](double x) {
    QString text = QObject::tr("<b>θ = %1°</b>").arg(x, 0, 'f', 1);
    const double load = plot.valueAt("load", x);
    const double assist = plot.valueAt("assist", x);
    if (!std::isnan(load)) text += QObject::tr("<br>Load %1 N·m").arg(load, 0, 'f', 2);
    if (!std::isnan(assist)) text += QObject::tr("<br>Assist %1 N·m").arg(assist, 0, 'f', 2);
    // The per cent only where the load is not about zero (the relaxed arm, D-FIT-5).
    if (!std::isnan(load) && !std::isnan(assist) && load > 0.05)
      text += QObject::tr("<br>Assist %1 % of the load").arg(100.0 * assist / load, 0, 'f', 0);
    return text;
  };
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
