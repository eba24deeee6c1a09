#pragma once
// One page drawn with QPainter and written to a file: the fitting report, the marker sheet and
// every exported plot go through it, so the screen, PDF, SVG and PNG share one drawing path.
// The format follows the file's extension: ".pdf" (vector, the page size given), ".svg"
// (vector) or ".png" (raster at `png_dpi`). The file is written atomically (the whole page is
// drawn in memory first), so a crash never leaves half a PDF.

#include <QPainter>
#include <QSizeF>
#include <functional>
#include <string>

namespace exo::widgets {

enum class PageSize { A4, Letter };

/// The page's size in millimetres (A4 210 x 297, Letter 215.9 x 279.4), portrait.
QSizeF pageSizeMm(PageSize size);

/// "pdf", "svg" or "png" from `path`'s extension (case-insensitive), or "" for any other.
std::string pageFormatOf(const std::string& path);

/// Sets `painter`'s font to `points` (1/72 inch on paper) in the millimetre coordinates that
/// writePage gives, on any of its devices.
void setPageFont(QPainter& painter, double points, bool bold = false);

/// Draws one page of `page_mm` with `draw` and writes it to `path` (format by extension; an
/// InputError naming "path" for any other). `draw` gets a painter whose coordinates are
/// millimetres from the page's top-left corner. A QApplication must exist
/// (ensureOffscreenApp() in a command-line program). Throws std::runtime_error when the file
/// cannot be written.
void writePage(const std::string& path, QSizeF page_mm, const std::function<void(QPainter&)>& draw,
               int png_dpi = 300);

}  // namespace exo::widgets
