#include "summary_html.hpp"

#include <QCoreApplication>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/widgets/theme.hpp"

namespace exo::studio {

namespace {
// The texts stay in the main window's translation context, where they were written.
QString tr(const char* text) {
  return QCoreApplication::translate("exo::studio::MainWindow", text);
}
}  // namespace

QString summaryHtml(const project::LoadResult& r, const project::MechanismResult& m, bool narrow) {
  const auto& s = r.wearer.segments;
  auto row = [](const QString& name, const QString& value) {
    return QString("<tr><td>%1</td><td align='right'><b>%2</b></td></tr>").arg(name, value);
  };
  QString load =
      "<table cellspacing='3'>" +
      row(tr("Peak load"), tr("%1 N·m at %2°")
                               .arg(r.peak.torque_Nm, 0, 'f', 2)
                               .arg(radToDeg(r.peak.angle_rad), 0, 'f', 1)) +
      row(tr("Device target (%1 at 90°)").arg(QString::fromStdString(describeAssistShare())),
          tr("%1 N·m").arg(r.target_torque_Nm, 0, 'f', 2)) +
      row(tr("Arm inertia"), tr("%1 kg·m²").arg(r.inertia_kgm2, 0, 'f', 3)) + "</table>";
  QString segments = "<table cellspacing='3'><tr><th></th><th>mass</th><th>length</th></tr>";
  const char* names[] = {"Upper arm", "Forearm", "Hand"};
  for (int i = 0; i < 3; ++i)
    segments += QString("<tr><td>%1</td><td>%2 kg</td><td>%3 m</td></tr>")
                    .arg(tr(names[i]))
                    .arg(s[static_cast<std::size_t>(i)].mass_kg, 0, 'f', 2)
                    .arg(s[static_cast<std::size_t>(i)].length_m, 0, 'f', 3);
  segments += "</table>";
  QString assist;
  if (!m.error.empty()) {
    assist = "<p style='color:" + widgets::toneCss(widgets::Tone::kError) + "'>" +
             QString::fromStdString(m.error).toHtmlEscaped() + "</p>";
  } else if (!m.torque_Nm.empty()) {
    const auto& mt = m.metrics;
    QString zeros, negative;
    for (const auto& z : mt.zones) {
      if (!torque::isNoAssistZone(z)) continue;
      QString& text = z.kind == "negative" ? negative : zeros;
      text += (text.isEmpty() ? "" : ", ") +
              tr("%1–%2°").arg(radToDeg(z.from_rad), 0, 'f', 0).arg(radToDeg(z.to_rad), 0, 'f', 0);
    }
    assist =
        "<table cellspacing='3'>" +
        row(tr("Peak assist"), tr("%1 N·m").arg(mt.peak.torque_Nm, 0, 'f', 2)) +
        row(tr("PATA"), tr("%1°").arg(radToDeg(mt.peak.angle_rad), 0, 'f', 1)) +
        (mt.critical_rad
             ? row(tr("Critical angle θc"), tr("%1°").arg(radToDeg(*mt.critical_rad), 0, 'f', 1))
             : QString()) +
        (m.assist_at_pata ? row(tr("Assist at PATA"),
                                tr("%1 % of the load").arg(100.0 * *m.assist_at_pata, 0, 'f', 0))
                          : QString()) +
        row(tr("Zero torque"), zeros.isEmpty() ? tr("none") : zeros) +
        (negative.isEmpty() ? QString() : row(tr("Pulls the arm down"), negative)) +
        row(tr("Max spring energy"), tr("%1 J").arg(mt.max_energy_J, 0, 'f', 2)) + "</table>";
  }
  if (narrow)  // a small screen: the segments under the load, two columns
    return "<table width='100%'><tr><td valign='top' width='50%'><h3>Arm load</h3>" + load +
           "<h3>Segments</h3>" + segments + "</td><td valign='top' width='50%'><h3>Assist</h3>" +
           assist + "</td></tr></table>";
  return "<table width='100%'><tr>"
         "<td valign='top' width='34%'><h3>Arm load</h3>" +
         load +
         "</td>"
         "<td valign='top' width='33%'><h3>Segments</h3>" +
         segments +
         "</td>"
         "<td valign='top' width='33%'><h3>Assist</h3>" +
         assist + "</td></tr></table>";
}

}  // namespace exo::studio
