#pragma once
// The printable marker sheet: ArUco markers at an exact physical size on one A4 or Letter page,
// each with its id, its segment and an arrow showing which way it goes on the body
// (D-IMAGING-1), plus a 100 mm scale bar to check the print. This header is the layout (what
// goes where, in metres); marker_sheet_drawing.hpp turns it into shapes, and widgets paints
// them to PDF, SVG or PNG (exo/widgets/marker_sheet_page.hpp, D-SHEET-QT-1).

#include <string>
#include <vector>

#include "exo/common/page_size.hpp"
#include "exo/imaging/marker_setup.hpp"

namespace exo::imaging {

struct MarkerSheetSpec {
  std::string dictionary = "DICT_4X4_50";
  std::vector<int> ids{0, 1, 2};
  double marker_m = 0.05;  ///< side of the black square (m), 0.01 to 0.18
  PageSize page = PageSize::A4;
  /// Segment of each id on the sheet's labels: ids equal to setup ids get "trunk" etc.
  MarkerSetup setup;
};

/// One marker's place on the page, in metres from the page's top-left corner.
struct MarkerPlacement {
  int id = 0;
  double x_m = 0.0;   ///< left edge of the black square
  double y_m = 0.0;   ///< top edge of the black square
  std::string label;  ///< e.g. "id 1 - upper arm"
};

struct MarkerSheetLayout {
  PageSize page = PageSize::A4;
  double page_width_m = 0.210;
  double page_height_m = 0.297;
  double margin_m = 0.015;      ///< page margin on every side
  double marker_m = 0.05;       ///< side of each black square
  double cut_margin_m = 0.009;  ///< white margin from the black square to the dashed cut line
  int cells = 6;                ///< cells along a marker's side, its black border included
  std::vector<MarkerPlacement> markers;
};

/// Places the markers in rows on one page of spec.page. InputError when the dictionary or an
/// id is invalid (field "ids"), an id repeats, the size is out of range (field "size_mm"), or
/// the markers do not fit one page (the message says how many do).
MarkerSheetLayout calcMarkerSheetLayout(const MarkerSheetSpec& spec);

}  // namespace exo::imaging
