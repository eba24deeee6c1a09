#pragma once
// Text on a page whose painter works in millimetres (writePage's), at an exact size in points.
// Qt rounds a font's size to whole units of the painter's coordinates, which in millimetres
// means steps of 2.83 pt (7 pt came out as 5.7 pt, 9 pt as 8.5 pt): so the text is drawn in
// a local system of 1/100 pt and the font's size is a whole number of those (D-SHEET-QT-2).

#include <QPainter>
#include <QPointF>
#include <QRectF>
#include <QString>

namespace exo::widgets {

/// Draws `text` in the application's font at `points` (1/72 in on paper), its baseline
/// starting at `baseline_mm`, with the painter's pen. The painter's state is left as it was.
void drawPageText(QPainter& painter, QPointF baseline_mm, const QString& text, double points,
                  bool bold = false);

/// Draws `text` wrapped at word boundaries within `box_mm` (its top left corner and width;
/// `flags` as QPainter::drawText's alignment) at `points`, and returns the height it took (mm).
/// The painter's state is left as it was.
double drawPageTextBox(QPainter& painter, const QRectF& box_mm, const QString& text, double points,
                       bool bold = false, int flags = Qt::AlignLeft | Qt::AlignTop);

/// How far drawPageText's text runs along its baseline (mm).
double pageTextWidthMm(const QString& text, double points, bool bold = false);

}  // namespace exo::widgets
