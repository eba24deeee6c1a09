// Paints the marker sheet's shapes (D-SHEET-QT-1). The page is in millimetres; the shapes are
// in metres. Each marker is one path of its black cells (runs of a row as one rectangle), so
// a PDF viewer fills it in one go with no hairline seams between cells, and it is filled
// aliased, so a 300 dpi PNG has exactly black and white pixels there.

#include "exo/widgets/marker_sheet_page.hpp"

#include <QPainterPath>
#include <QPen>
#include <QPolygonF>
#include <cmath>

#include "exo/widgets/page_text.hpp"
#include "exo/widgets/page_writer.hpp"

namespace exo::widgets {
namespace {

constexpr double kMmPerM = 1000.0;

QPointF mm(double x_m, double y_m) {
  return {x_m * kMmPerM, y_m * kMmPerM};
}

QColor grey(double level) {
  const int v = static_cast<int>(std::lround(level * 255.0));
  return {v, v, v};
}

QPainterPath markerPath(const imaging::SheetMarker& m) {
  QPainterPath path;
  const double cell = m.side_m / m.cells;
  for (int r = 0; r < m.cells; ++r) {
    int c = 0;
    while (c < m.cells) {
      if (!m.isBlack(r, c)) {
        ++c;
        continue;
      }
      int end = c;
      while (end < m.cells && m.isBlack(r, end)) ++end;
      // Edges from the marker's origin and the cell index, never accumulated.
      const QPointF tl = mm(m.x_m + c * cell, m.y_m + r * cell);
      const QPointF br = mm(m.x_m + end * cell, m.y_m + (r + 1) * cell);
      path.addRect(QRectF(tl, br));
      c = end;
    }
  }
  return path;
}

void paintLine(QPainter& p, const imaging::SheetLine& l) {
  QPen pen(grey(l.grey), l.width_m * kMmPerM, Qt::SolidLine, Qt::FlatCap);
  if (l.dash_m > 0.0) {
    const double units = l.dash_m / l.width_m;  // a dash pattern is in pen widths
    pen.setDashPattern({units, units});
  }
  p.setPen(pen);
  p.setBrush(Qt::NoBrush);
  p.drawLine(mm(l.x0_m, l.y0_m), mm(l.x1_m, l.y1_m));
}

}  // namespace

void paintMarkerSheet(QPainter& painter, const imaging::MarkerSheetDrawing& drawing) {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, false);
  painter.setPen(Qt::NoPen);
  painter.setBrush(Qt::black);
  for (const auto& m : drawing.markers) painter.drawPath(markerPath(m));
  painter.setRenderHint(QPainter::Antialiasing, true);
  for (const auto& l : drawing.lines) paintLine(painter, l);
  painter.setPen(Qt::NoPen);
  painter.setBrush(Qt::black);
  for (const auto& t : drawing.triangles)
    painter.drawPolygon(
        QPolygonF{mm(t.a.x_m, t.a.y_m), mm(t.b.x_m, t.b.y_m), mm(t.c.x_m, t.c.y_m)});
  painter.setPen(Qt::black);
  for (const auto& t : drawing.texts)
    drawPageText(painter, mm(t.x_m, t.baseline_m), QString::fromStdString(t.text), t.size_pt,
                 t.bold);
  painter.restore();
}

void writeMarkerSheet(const std::string& path, const imaging::MarkerSheetSpec& spec) {
  const imaging::MarkerSheetDrawing drawing = imaging::calcMarkerSheetDrawing(spec);
  writePage(
      path, pageSizeMm(spec.page), [&](QPainter& p) { paintMarkerSheet(p, drawing); }, 300,
      drawing.title);
}

}  // namespace exo::widgets
