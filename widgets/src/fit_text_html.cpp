#include "fit_text_html.hpp"

#include <QObject>

#include "exo/common/units.hpp"
#include "exo/widgets/theme.hpp"

namespace exo::widgets {
namespace {
QString esc(const std::string& s) {
  return QString::fromStdString(s).toHtmlEscaped();
}
QString row(const QString& label, const QString& value) {
  return "<tr><td style='color:" + toneCss(Tone::kMuted) + "'>" + label +
         "&nbsp;&nbsp;</td><td><b>" + value + "</b></td></tr>";
}
QString percent(const std::optional<double>& fraction) {
  return fraction ? QString::number(100.0 * *fraction, 'f', 0) + " %" : QString("–");
}
QString deg(double rad) {
  return QString::number(radToDeg(rad), 'f', 1) + "°";
}
QString nm(double v) {
  return QString::number(v, 'f', 2) + " N·m";
}
}  // namespace

QString settingsHtml(const fitting::DeviceFit& f) {
  if (!f.refusal.empty())
    return "<p style='color:" + toneCss(Tone::kError) + "'>" + esc(f.refusal) + "</p>";
  QString html = "<b>" + QObject::tr("Settings to make") + "</b><table cellspacing='2'>";
  for (const fitting::SettingLine& line : fitting::describeSettings(f))
    if (line.label.rfind("Level ", 0) != 0 || line.label == "Level 0")  // levels: the table
      html += row(esc(line.label), esc(line.value));
  return html + "</table>";
}

QString assistHtml(const fitting::FitRequest& rq, const fitting::DeviceFit& f) {
  if (!f.refusal.empty()) return QString();
  QString zones;
  for (const rom::ZeroTorqueZone& z : f.zero_zones)
    zones += (zones.isEmpty() ? "" : ", ") + deg(z.wearer_from_rad) + "–" + deg(z.wearer_to_rad);
  return "<table cellspacing='2'>" +
         row(QObject::tr("Assist at %1").arg(deg(rq.task_rad)),
             QObject::tr("%1 of %2 load = %3")
                 .arg(nm(f.assist_at_task_Nm), nm(f.load_at_task_Nm), percent(f.assist_fraction))) +
         row(QObject::tr("Peak"),
             QObject::tr("%1 at %2").arg(nm(f.peak_torque_Nm), deg(f.pata_rad))) +
         row(QObject::tr("The setting follows"), esc(fitting::describeTarget(rq, f))) +
         (f.rom.valid
              ? row(QObject::tr("Range of motion left"),
                    QObject::tr("up to %1 forward, %2 side to side")
                        .arg(deg(f.safety.sagittal_max_within_rad), deg(f.rom.horizontalRange())))
              : QString()) +
         row(QObject::tr("No torque"), zones.isEmpty() ? QObject::tr("none") : zones) + "</table>";
}

QString summaryHtml(const fitting::DeviceFit& f) {
  QString text;
  for (const std::string& s : f.summary) text += (text.isEmpty() ? "" : " ") + esc(s);
  return text.isEmpty() ? QString()
                        : "<p><b>" + QObject::tr("In plain words") + "</b><br>" + text + "</p>";
}

QString warningsHtml(const std::vector<fitting::FitWarning>& warnings) {
  QString html;
  for (const fitting::FitWarning& w : warnings)
    html += QString("<p style='color:%1'>%2 %3</p>")
                .arg(toneCss(w.caution ? Tone::kCaution : Tone::kError),
                     w.caution ? QObject::tr("Caution:") : QObject::tr("Warning:"), esc(w.text));
  return html;
}

QString compareHtml(const fitting::FitRequest& rq, const std::vector<fitting::DeviceFit>& fits) {
  QString head = "<tr><td></td>", setting = "<tr><td style='color:" + toneCss(Tone::kMuted) + "'>" +
                                            QObject::tr("Setting") + "</td>";
  QString assist = "<tr><td style='color:" + toneCss(Tone::kMuted) + "'>" +
                   QObject::tr("Assist at %1").arg(deg(rq.task_rad)) + "</td>";
  QString share =
      "<tr><td style='color:" + toneCss(Tone::kMuted) + "'>" + QObject::tr("Of the load") + "</td>";
  QString pata = "<tr><td style='color:" + toneCss(Tone::kMuted) + "'>PATA</td>";
  QString warn =
      "<tr><td style='color:" + toneCss(Tone::kMuted) + "'>" + QObject::tr("Warnings") + "</td>";
  for (const fitting::DeviceFit& f : fits) {
    head += "<th>" + esc(f.title) + "</th>";
    const auto lines = fitting::describeSettings(f);
    setting += "<td>" +
               (f.refusal.empty() && !lines.empty()
                    ? esc(lines.front().label) + ": " + esc(lines.front().value)
                    : esc(f.refusal)) +
               "</td>";
    assist +=
        "<td><b>" + (f.refusal.empty() ? nm(f.assist_at_task_Nm) : QString("–")) + "</b></td>";
    share +=
        "<td><b>" + (f.refusal.empty() ? percent(f.assist_fraction) : QString("–")) + "</b></td>";
    pata += "<td>" + (f.refusal.empty() ? deg(f.pata_rad) : QString("–")) + "</td>";
    int n = 0;
    for (const fitting::FitWarning& w : f.warnings) n += w.caution ? 0 : 1;
    warn += "<td>" + QString::number(n) + "</td>";
  }
  return "<table cellspacing='4'>" + head + "</tr>" + setting + "</tr>" + assist + "</tr>" + share +
         "</tr>" + pata + "</tr>" + warn + "</tr></table>";
}

}  // namespace exo::widgets
