// The controller view's summary beside seed 002's figures (controller_summary.hpp).

#include "controller_summary.hpp"

#include <QCoreApplication>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/units.hpp"
#include "exo/control/preview_policy.hpp"

namespace exo::widgets {

QString controllerSummaryHtml(const control::PreviewOutcome& o, const control::DriveParams& d) {
  using namespace exo::control;
  const auto tr = [](const char* text) {
    return QCoreApplication::translate("ControllerPanel", text);
  };
  const control::Seed002Figures& fig = control::seed002Figures();
  auto row = [](const QString& name, const QString& value, const QString& paper = QString()) {
    return QString("<tr><td>%1</td><td align='right'><b>%2</b></td><td>%3</td></tr>")
        .arg(name, value, paper);
  };
  const QString head = "<table cellspacing='3'><tr><th></th><th align='right'>" + tr("model") +
                       "</th><th align='left'>" + tr("seed 002") + "</th></tr>";
  QString stab = tr("spectral radius %1 (%2)")
                     .arg(o.stability.spectral_radius, 0, 'f', 4)
                     .arg(o.stability.stable ? tr("stable") : tr("unstable"));
  if (!o.result && o.stability.summary.empty()) return QString();  // refused before the loop check
  if (!o.result)
    return "<h3>" + tr("Position loop") + "</h3><p>" + stab.toHtmlEscaped() + "</p><p>" +
           QString::fromStdString(o.stability.summary).toHtmlEscaped() + "</p>";
  const PreviewResult& r = *o.result;
  const PaperComparison& c = o.paper;
  QString t = "<h3>" + tr("Beside seed 002") + "</h3>" + head;
  if (r.captured_pata_rad && r.capture_time_s)
    t += row(tr("Captured PATA"), tr("%1° at %2 s")
                                      .arg(radToDeg(*r.captured_pata_rad), 0, 'f', 1)
                                      .arg(*r.capture_time_s, 0, 'f', 2));
  else
    t += row(tr("Captured PATA"), tr("none"));
  t += row(tr("Level 1 target τd"), tr("%1 N·m").arg(r.target_torque_Nm, 0, 'f', 2),
           tr("%1 of τload(90°)").arg(QString::fromStdString(describeAssistShare())));
  if (c.level_steps > 0) {
    t += row(tr("Nut travel per level (%1 steps)").arg(c.level_steps),
             tr("%1 mm").arg(c.mean_step_m * 1e3, 0, 'f', 3),
             tr("+6 mm command; measured %1 ± %2 mm")
                 .arg(fig.step_m * 1e3, 0, 'f', 3)
                 .arg(fig.step_sd_m * 1e3, 0, 'f', 3));
    t += row(tr("Worst step error"), tr("%1 mm").arg(c.max_step_error_m * 1e3, 0, 'f', 3));
    t += row(tr("Level change, press to settled"), tr("%1 s").arg(c.mean_step_time_s, 0, 'f', 2),
             tr("not reported"));
    t += row(tr("Switch to motor command"), tr("%1 ms").arg(c.latency_s * 1e3, 0, 'f', 0),
             tr("%1 ± %2 ms response")
                 .arg(fig.response_s * 1e3, 0, 'f', 0)
                 .arg(fig.response_sd_s * 1e3, 0, 'f', 0));
    t += row(tr("Energy per level change"), tr("%1 J").arg(c.mean_step_energy_J, 0, 'f', 2));
    t += row(tr("Mean power in a level change"), tr("%1 W").arg(c.mean_step_power_W, 0, 'f', 2),
             tr("%1 W").arg(fig.step_power_W, 0, 'f', 1));
    t += row(tr("Battery life, paper's method"), tr("%1 h").arg(c.paper_style_life_h, 0, 'f', 1),
             tr("about %1 h").arg(fig.battery_life_h, 0, 'f', 0));
  } else {
    t += row(tr("Level changes"), tr("none settled"),
             tr("%1 W per transition").arg(fig.step_power_W, 0, 'f', 1));
  }
  t += row(tr("Battery life, this sequence repeated"), tr("%1 h").arg(r.battery_life_h, 0, 'f', 1),
           tr("%1 Wh pack, %2 motors")
               .arg(d.battery_energy_J / 3600.0, 0, 'f', 1)
               .arg(d.motors, 0, 'f', 0));
  const ShoulderEffort& ef = r.effort;
  t += row(tr("Shoulder effort, rms (peak)"),
           tr("%1 N·m (%2)").arg(ef.rms_Nm, 0, 'f', 2).arg(ef.peak_Nm, 0, 'f', 2),
           tr("without the device %1 N·m (%2): %3 % taken")
               .arg(ef.unassisted_rms_Nm, 0, 'f', 2)
               .arg(ef.unassisted_peak_Nm, 0, 'f', 2)
               .arg(100.0 * ef.relief(), 0, 'f', 0));
  t += row(tr("Arm inertia about the shoulder"), tr("%1 kg·m²").arg(ef.arm_inertia_kgm2, 0, 'f', 4),
           tr("peak inertial torque %1 N·m").arg(ef.peak_inertial_Nm, 0, 'f', 2));
  t += row(tr("Mean battery power per motor"), tr("%1 W").arg(r.mean_battery_W, 0, 'f', 3));
  t += row(tr("Peak motor current"), tr("%1 A").arg(r.peak_current_A, 0, 'f', 3));
  t += row(tr("Energy balance residual"), tr("%1 J").arg(r.balance_residual_J, 0, 'g', 2));
  t += row(tr("Position loop"), stab);
  t += "</table>";
  // The transitions, one row each.
  t += "<h3>" + tr("Transitions") + "</h3><table cellspacing='3'><tr><th>" + tr("press (s)") +
       "</th><th>" + tr("modes") + "</th><th>" + tr("travel (mm)") + "</th><th>" + tr("time (s)") +
       "</th><th>" + tr("energy (J)") + "</th><th>" + tr("result") + "</th></tr>";
  for (const Transition& x : r.transitions)
    t += QString(
             "<tr><td align='right'>%1</td><td>%2 → %3%4</td><td align='right'>%5</td><td "
             "align='right'>%6</td>"
             "<td align='right'>%7</td><td>%8</td></tr>")
             .arg(x.start_s, 0, 'f', 1)
             .arg(x.from_mode)
             .arg(x.to_mode)
             .arg(x.kind == "pata_rod" ? tr(" (rod)") : QString())
             .arg((x.to_m - x.from_m) * 1e3, 0, 'f', 2)
             .arg(x.reached ? QString::number(x.duration_s, 'f', 2) : QString("–"))
             .arg(x.energy_J, 0, 'f', 2)
             .arg(QString::fromStdString(x.ended).toHtmlEscaped());
  t += "</table>";
  return t;
}

}  // namespace exo::widgets
