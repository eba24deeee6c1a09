#include "exo/widgets/page_text.hpp"

#include <QFont>
#include <QFontInfo>
#include <QFontMetricsF>

namespace exo::widgets {
namespace {
constexpr double kUnitsPerPoint = 100.0;  // the local unit: 1/100 pt
constexpr double kMmPerUnit = 25.4 / 72.0 / kUnitsPerPoint;

// The application's font under its real family name. A pixel size is in the painter's units,
// whatever the device's resolution; no hinting, so the glyphs' advances are the font's design
// widths, the same on every device.
QFont pageFont(double points, bool bold) {
  QFont font;
  font.setFamily(QFontInfo(font).family());  // "DejaVu Sans", not "Sans Serif", in an SVG
  font.setPixelSize(qRound(points * kUnitsPerPoint));
  font.setBold(bold);
  font.setHintingPreference(QFont::PreferNoHinting);
  // No ligatures: a key id "79fffd..." printed as "79ﬀfd..." cannot be typed or searched back,
  // nor "ﬂexion" found in the PDF (the report's hash check failed on such keys; D-ONE-14).
  font.setStyleStrategy(QFont::PreferNoShaping);
  return font;
}
}  // namespace

void drawPageText(QPainter& painter, QPointF baseline_mm, const QString& text, double points,
                  bool bold) {
  painter.save();
  painter.translate(baseline_mm);
  painter.scale(kMmPerUnit, kMmPerUnit);
  painter.setFont(pageFont(points, bold));
  painter.drawText(QPointF(0.0, 0.0), text);
  painter.restore();
}

double drawPageTextBox(QPainter& painter, const QRectF& box_mm, const QString& text, double points,
                       bool bold, int flags) {
  painter.save();
  painter.translate(box_mm.topLeft());
  painter.scale(kMmPerUnit, kMmPerUnit);
  painter.setFont(pageFont(points, bold));
  const QRectF box(0.0, 0.0, box_mm.width() / kMmPerUnit, box_mm.height() / kMmPerUnit);
  QRectF used;
  painter.drawText(box, flags | Qt::TextWordWrap, text, &used);
  painter.restore();
  return used.height() * kMmPerUnit;
}

double pageTextWidthMm(const QString& text, double points, bool bold) {
  return QFontMetricsF(pageFont(points, bold)).horizontalAdvance(text) * kMmPerUnit;
}

}  // namespace exo::widgets
