#include "exo/widgets/controller_plots.hpp"

#include <QChart>
#include <QFont>
#include <QGridLayout>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "exo/common/units.hpp"
#include "exo/widgets/curve_plot.hpp"

namespace exo::widgets {

using namespace exo::control;

namespace {

const QColor kBlue(0x1f, 0x77, 0xb4), kOrange(0xff, 0x7f, 0x0e), kGreen(0x2c, 0xa0, 0x2c),
    kRed(0xd6, 0x27, 0x28), kPurple(0x94, 0x67, 0xbd), kGrey(0x7f, 0x7f, 0x7f);

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> o(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) o[i] = k * v[i];
  return o;
}

CurvePlot* makePlot(const char* name, const QString& title, const QString& y_title) {
  auto* p = new CurvePlot;
  p->setObjectName(name);
  p->setMinimumSize(300, 220);
  p->setAxes(title, QObject::tr("Time (s)"), 0.0, 1.0, y_title);
  QFont small = p->chart()->legend()->font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  p->chart()->legend()->setFont(small);
  p->axisX()->setTickType(QValueAxis::TicksDynamic);
  p->axisX()->setTickAnchor(0.0);
  return p;
}

// A time-axis tick interval of 1, 2 or 5 x 10^n giving at most about 5 labels over `range`.
double niceInterval(double range) {
  const double raw = std::max(range, 1e-6) / 5.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double k : {1.0, 2.0, 5.0})
    if (k * mag >= raw) return k * mag;
  return 10.0 * mag;
}

}  // namespace

ControllerPlots::ControllerPlots(QWidget* parent) : QWidget(parent) {
  setObjectName("controller_plots");
  arm_ = makePlot("controller_arm_plot", tr("Arm angle and captured PATA"), tr("Angle (deg)"));
  nut_ = makePlot("controller_nut_plot", tr("Nut travel: motor target and actual"),
                  tr("Nut travel (mm)"));
  torque_ = makePlot("controller_torque_plot", tr("Torque at the shoulder: load, assist, wearer"),
                     tr("Torque (N·m)"));
  power_ = makePlot("controller_power_plot", tr("Motor current and battery power"),
                    tr("Current (A) / power (W)"));
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->addWidget(arm_, 0, 0);
  grid->addWidget(nut_, 0, 1);
  grid->addWidget(torque_, 1, 0);
  grid->addWidget(power_, 1, 1);
}

void ControllerPlots::clearCurves() {
  arm_->removeCurve("arm");
  arm_->removeCurve("pata");
  nut_->removeCurve("target");
  nut_->removeCurve("actual");
  for (int i = 1; i <= 3; ++i) nut_->removeCurve(QString("level%1").arg(i));
  torque_->removeCurve("assist");
  torque_->removeCurve("tau_d");
  torque_->removeCurve("load");
  torque_->removeCurve("shoulder");
  power_->removeCurve("current");
  power_->removeCurve("power");
}

void ControllerPlots::draw(const PreviewResult& result) {
  const PreviewResult& r = result;
  const PreviewSeries& s = r.series;
  const double t_end = s.time_s.empty() ? 1.0 : s.time_s.back();
  for (CurvePlot* p : {arm_, nut_, torque_, power_}) {
    p->axisX()->setRange(0.0, t_end);
    p->axisX()->setTickInterval(niceInterval(t_end));
  }
  arm_->setCurve("arm", tr("Arm"), s.time_s, scaled(s.arm_rad, 180.0 / kPi), QPen(kBlue, 1.5));
  if (r.captured_pata_rad && r.capture_time_s)
    arm_->setCurve("pata", tr("PATA %1°").arg(radToDeg(*r.captured_pata_rad), 0, 'f', 1),
                   {*r.capture_time_s, t_end},
                   {radToDeg(*r.captured_pata_rad), radToDeg(*r.captured_pata_rad)},
                   QPen(kRed, 2.0, Qt::DashLine));
  else
    arm_->removeCurve("pata");
  nut_->setCurve("target", tr("Target"), s.time_s, scaled(s.nut_target_m, 1e3),
                 QPen(kGrey, 2.0, Qt::DashLine));
  nut_->setCurve("actual", tr("Actual"), s.time_s, scaled(s.nut_travel_m, 1e3), QPen(kOrange, 1.5));
  const ModeTravelTable& L = r.task_levels ? *r.task_levels : r.levels;
  for (std::size_t i = 0; i < 3; ++i)
    nut_->setCurve(QString("level%1").arg(i + 1), i == 0 ? tr("Levels") : QString(), {0.0, t_end},
                   {L.travel_m[i] * 1e3, L.travel_m[i] * 1e3}, QPen(kGreen, 1.0, Qt::DotLine));
  // The wearer's side (D-CONTROL-16): the arm's load with its inertia, and what is left to the
  // wearer's own muscles once the device assists.
  std::vector<double> load(s.load_torque_Nm.size());
  for (std::size_t i = 0; i < load.size(); ++i)
    load[i] = s.load_torque_Nm[i] + s.inertial_torque_Nm[i];
  torque_->setCurve("load", tr("Arm load + inertia"), s.time_s, load,
                    QPen(kBlue, 1.0, Qt::DashLine));
  torque_->setCurve("assist", tr("Assist"), s.time_s, s.assist_torque_Nm, QPen(kGreen, 1.5));
  torque_->setCurve("shoulder", tr("Wearer"), s.time_s, s.shoulder_torque_Nm, QPen(kPurple, 1.5));
  torque_->setCurve("tau_d", tr("τd %1").arg(r.target_torque_Nm, 0, 'f', 2), {0.0, t_end},
                    {r.target_torque_Nm, r.target_torque_Nm}, QPen(kRed, 1.0, Qt::DashLine));
  power_->setCurve("current", tr("Current (A)"), s.time_s, s.current_A, QPen(kPurple, 1.5));
  power_->setCurve("power", tr("Battery (W)"), s.time_s, s.battery_W, QPen(kOrange, 1.5));
  // Only the first level line carries a legend entry.
  for (int i = 2; i <= 3; ++i)
    if (auto* c = nut_->curve(QString("level%1").arg(i)))
      for (QLegendMarker* m : nut_->chart()->legend()->markers(c)) m->setVisible(false);
}

}  // namespace exo::widgets
