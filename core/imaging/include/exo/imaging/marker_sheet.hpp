#pragma once
// The printable marker sheet: ArUco markers at an exact physical size on an A4 page, each with
// its id, its segment and an arrow showing which way it goes on the body (D-IMAGING-1), plus a
// 100 mm scale bar to check the print. PDF is written as vector graphics (exact size at any
// printer resolution, D-IMAGING-4); PNG as a 300 dpi raster with its resolution stored in the
// file (pHYs chunk).

#include <string>
#include <vector>

#include "exo/imaging/marker_setup.hpp"

namespace exo::imaging {

struct MarkerSheetSpec {
  std::string dictionary = "DICT_4X4_50";
  std::vector<int> ids{0, 1, 2};
  double marker_m = 0.05;  ///< side of the black square (m), 0.01 to 0.18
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
  double page_width_m = 0.210;  ///< A4
  double page_height_m = 0.297;
  double marker_m = 0.05;
  std::vector<MarkerPlacement> markers;
};

/// Places the markers in rows on one A4 page. InputError when the dictionary or an id is
/// invalid (field "ids"), an id repeats, the size is out of range (field "size_mm"), or the
/// markers do not fit one page (the message says how many do).
MarkerSheetLayout calcMarkerSheetLayout(const MarkerSheetSpec& spec);

/// The sheet as a PDF document (one A4 page, vector drawing, base-14 Helvetica text).
std::string formatMarkerSheetPdf(const MarkerSheetSpec& spec);

/// Writes the sheet atomically; ".pdf" gives PDF, ".png" a 300 dpi PNG (InputError for any
/// other extension, field "output").
void writeMarkerSheet(const std::string& path, const MarkerSheetSpec& spec);

}  // namespace exo::imaging
