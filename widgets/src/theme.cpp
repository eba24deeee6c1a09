#include "exo/widgets/theme.hpp"

#include <QAbstractAxis>
#include <QApplication>
#include <QChart>
#include <QLegend>
#include <QStyle>
#include <QStyleFactory>
#include <QWidget>
#include <QXYSeries>

namespace exo::widgets {
namespace {

Theme g_theme = Theme::kSystem;

// The platform's style and palette as at start-up, for going back to "system".
struct SystemLook {
  QString style;
  QPalette palette;
};
SystemLook& systemLook() {
  static SystemLook look{QApplication::style()->name(), QApplication::palette()};
  return look;
}

QPalette darkPalette() {
  // Greys with enough contrast for text (WCAG AA: >= 4.5:1 against the window).
  const QColor window(0x2b, 0x2d, 0x30), base(0x1f, 0x21, 0x24), text(0xe8, 0xe8, 0xe8),
      button(0x3a, 0x3d, 0x41), disabled(0x80, 0x80, 0x80);
  QPalette p;
  p.setColor(QPalette::Window, window);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, base);
  p.setColor(QPalette::AlternateBase, QColor(0x2a, 0x2c, 0x2f));
  p.setColor(QPalette::ToolTipBase, QColor(0x3c, 0x3f, 0x43));
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::PlaceholderText, QColor(0x9a, 0x9a, 0x9a));
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, button);
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::BrightText, QColor(0xff, 0x6b, 0x6b));
  p.setColor(QPalette::Light, QColor(0x50, 0x53, 0x58));
  p.setColor(QPalette::Midlight, QColor(0x45, 0x48, 0x4c));
  p.setColor(QPalette::Mid, QColor(0x5a, 0x5d, 0x62));
  p.setColor(QPalette::Dark, QColor(0x1a, 0x1b, 0x1d));
  p.setColor(QPalette::Shadow, QColor(0x10, 0x10, 0x10));
  p.setColor(QPalette::Highlight, QColor(0x2f, 0x6f, 0xd0));
  p.setColor(QPalette::HighlightedText, Qt::white);
  p.setColor(QPalette::Link, QColor(0x6c, 0xb4, 0xff));
  p.setColor(QPalette::LinkVisited, QColor(0xb3, 0x8c, 0xff));
  for (auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
    p.setColor(QPalette::Disabled, role, disabled);
  p.setColor(QPalette::Disabled, QPalette::Base, window);
  return p;
}

constexpr const char* kToneProperty = "exo_tone";

void applyTone(QWidget* w) {
  const QVariant v = w->property(kToneProperty);
  if (!v.isValid() || v.toInt() < 0) {
    w->setStyleSheet({});
    return;
  }
  const QColor c = toneColour(static_cast<Tone>(v.toInt()), QApplication::palette());
  const QString sheet = QString("color: %1;").arg(c.name());
  if (w->styleSheet() != sheet) w->setStyleSheet(sheet);  // a new sheet sends events of its own
}

}  // namespace

QString themeName(Theme theme) {
  switch (theme) {
    case Theme::kLight:
      return "light";
    case Theme::kDark:
      return "dark";
    case Theme::kSystem:
      break;
  }
  return "system";
}

std::optional<Theme> themeFromName(const QString& name) {
  for (Theme t : {Theme::kSystem, Theme::kLight, Theme::kDark})
    if (themeName(t) == name) return t;
  return std::nullopt;
}

QPalette lightPalette() {
  QStyle* fusion = QStyleFactory::create("Fusion");
  QPalette p = fusion->standardPalette();
  delete fusion;
  return p;
}

void applyTheme(Theme theme) {
  const SystemLook& system = systemLook();  // taken before the first change
  if (theme == Theme::kSystem) {
    QApplication::setStyle(system.style);
    QApplication::setPalette(system.palette);
  } else {
    QApplication::setStyle("Fusion");
    QApplication::setPalette(theme == Theme::kDark ? darkPalette() : lightPalette());
  }
  g_theme = theme;
  // Toned labels carry a style sheet, which keeps Qt's palette change from reaching a child
  // widget: they are re-coloured here, hidden ones too.
  for (QWidget* w : QApplication::allWidgets())
    if (w->property(kToneProperty).isValid()) applyTone(w);
}

Theme currentTheme() {
  return g_theme;
}

bool isDark(const QPalette& palette) {
  return palette.color(QPalette::Window).lightness() < 128;
}

QColor toneColour(Tone tone, const QPalette& palette) {
  const bool dark = isDark(palette);
  switch (tone) {
    case Tone::kMuted:
      return dark ? QColor(0xa8, 0xa8, 0xa8) : QColor(0x55, 0x55, 0x55);
    case Tone::kCaution:
      return dark ? QColor(0xf0, 0xb4, 0x50) : QColor(0x8a, 0x5a, 0x00);
    case Tone::kError:
      break;
  }
  return dark ? QColor(0xff, 0x7b, 0x7b) : QColor(0xb0, 0x00, 0x20);
}

QString toneCss(Tone tone) {
  return toneColour(tone, QApplication::palette()).name();
}

void setTone(QWidget* label, std::optional<Tone> tone) {
  label->setProperty(kToneProperty, tone ? static_cast<int>(*tone) : -1);
  applyTone(label);
}

QColor themedColour(const QColor& colour, const QPalette& palette) {
  if (!isDark(palette) || colour.hslSaturation() > 40 || colour.lightness() >= 140) return colour;
  QColor light = colour;
  light.setHsl(colour.hslHue(), colour.hslSaturation(), 255 - colour.lightness() + 40,
               colour.alpha());
  return light;
}

void styleChart(QChart& chart, const QPalette& palette) {
  const QColor text = palette.color(QPalette::WindowText);
  const QColor base = palette.color(QPalette::Base);
  QColor grid = palette.color(QPalette::Mid);
  grid.setAlpha(isDark(palette) ? 150 : 110);
  chart.setBackgroundBrush(base);
  chart.setBackgroundPen(Qt::NoPen);
  chart.setTitleBrush(text);
  chart.legend()->setLabelColor(text);
  for (QAbstractSeries* series : chart.series()) {
    auto* xy = qobject_cast<QXYSeries*>(series);
    const QVariant given = series->property("exo_colour");
    if (xy && given.isValid()) xy->setColor(themedColour(given.value<QColor>(), palette));
  }
  for (QAbstractAxis* axis : chart.axes()) {
    axis->setLabelsColor(text);
    axis->setTitleBrush(text);
    axis->setLinePenColor(palette.color(QPalette::Mid));
    axis->setGridLineColor(grid);
  }
}

}  // namespace exo::widgets
