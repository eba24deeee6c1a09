#pragma once
// The marker sheet as shapes to paint, in metres from the page's top-left corner (y down): the
// markers as grids of black cells, lines, filled triangles and text lines. No drawing library
// here: widgets paints it with QPainter (exo/widgets/marker_sheet_page.hpp), so the PDF, the
// SVG and the PNG come from one drawing (D-SHEET-QT-1).

#include <cstdint>
#include <string>
#include <vector>

#include "exo/imaging/marker_sheet.hpp"

namespace exo::imaging {

/// One marker: `cells` x `cells` squares (its black border included) of side side_m / cells.
struct SheetMarker {
  int id = 0;
  double x_m = 0.0;     ///< left edge of the black square
  double y_m = 0.0;     ///< top edge of the black square
  double side_m = 0.0;  ///< the stated marker size
  int cells = 0;
  std::vector<std::uint8_t> black;  ///< row-major, top row first; 1 = black, 0 = white
  bool isBlack(int row, int col) const {
    return black[static_cast<std::size_t>(row * cells + col)] != 0;
  }
};

struct SheetLine {
  double x0_m = 0.0, y0_m = 0.0, x1_m = 0.0, y1_m = 0.0;
  double width_m = 0.0;
  double grey = 0.0;    ///< 0 = black, 1 = white
  double dash_m = 0.0;  ///< length of each dash and of each gap; 0 = solid
};

struct SheetPoint {
  double x_m = 0.0, y_m = 0.0;
};

struct SheetTriangle {  ///< filled black
  SheetPoint a, b, c;
};

struct SheetText {  ///< one line, black, left-aligned
  double x_m = 0.0;
  double baseline_m = 0.0;  ///< y of the baseline
  std::string text;         ///< ASCII
  double size_pt = 10.0;    ///< font size in points (1/72 in on paper)
  bool bold = false;
};

struct MarkerSheetDrawing {
  double page_width_m = 0.0, page_height_m = 0.0;
  double margin_m = 0.0;  ///< nothing is drawn closer to the page's edge
  std::string title;      ///< the document's title (PDF and SVG metadata)
  std::vector<SheetMarker> markers;
  std::vector<SheetLine> lines;
  std::vector<SheetTriangle> triangles;
  std::vector<SheetText> texts;
};

/// The sheet's shapes for `spec` (calcMarkerSheetLayout's InputErrors for a bad spec): the
/// header, every marker with its cut line, arrow and labels, and the 100 mm scale bar.
MarkerSheetDrawing calcMarkerSheetDrawing(const MarkerSheetSpec& spec);

}  // namespace exo::imaging
