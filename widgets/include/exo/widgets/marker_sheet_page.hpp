#pragma once
// The printable marker sheet painted with QPainter: core/imaging lays it out and gives its
// shapes (exo/imaging/marker_sheet_drawing.hpp); this paints them, on a page of writePage or
// on any painter in millimetres, so the PDF, the SVG and the PNG are one drawing
// (D-SHEET-QT-1).

#include <QPainter>
#include <string>

#include "exo/imaging/marker_sheet_drawing.hpp"

namespace exo::widgets {

/// Paints `drawing` on `painter`, whose coordinates are millimetres from the page's top-left
/// corner (writePage's). The markers' cells are filled without antialiasing, so on a raster
/// every pixel of a marker is black or white and the module edges are sharp.
void paintMarkerSheet(QPainter& painter, const imaging::MarkerSheetDrawing& drawing);

/// Lays out the sheet for `spec` on spec.page and writes it atomically: ".pdf" (vector, the
/// exact page size), ".svg" (vector) or ".png" (300 dpi, the resolution stored in the file).
/// InputError for a bad spec (calcMarkerSheetLayout) or another extension (field "path").
/// Needs a QApplication (ensureOffscreenApp() in a command-line program).
void writeMarkerSheet(const std::string& path, const imaging::MarkerSheetSpec& spec);

}  // namespace exo::widgets
