#pragma once
// One page drawn with QPainter and written to a file: the fitting report, the marker sheet and
// every exported plot go through it, so the screen, PDF, SVG and PNG share one drawing path.
// The format follows the file's extension: ".pdf" (vector, the page size given), ".svg"
// (vector, the page size given) or ".png" (raster at `png_dpi`, the resolution stored in the
// file). The file is written atomically (the whole page is drawn in memory first), so a crash
// never leaves half a PDF. Text on such a page: page_text.hpp (D-SHEET-QT-2).

#include <QPainter>
#include <QSizeF>
#include <functional>
#include <string>

#include "exo/common/page_size.hpp"

namespace exo::widgets {

using PageSize = exo::PageSize;  // one list of paper sizes, core's (the layouts need it too)

/// The page's size in millimetres (A4 210 x 297, Letter 215.9 x 279.4), portrait.
QSizeF pageSizeMm(PageSize size);

/// "pdf", "svg" or "png" from `path`'s extension (case-insensitive), or "" for any other.
std::string pageFormatOf(const std::string& path);

/// Draws one page of `page_mm` with `draw` and writes it to `path` (format by extension; an
/// InputError naming "path" for any other). `draw` gets a painter whose coordinates are
/// millimetres from the page's top-left corner. `title` is the document's title (PDF and SVG
/// metadata, the PNG's "Title" text). A QApplication must exist (ensureOffscreenApp() in a
/// command-line program). Throws std::runtime_error when the file cannot be written.
void writePage(const std::string& path, QSizeF page_mm, const std::function<void(QPainter&)>& draw,
               int png_dpi = 300, const std::string& title = {});

}  // namespace exo::widgets
