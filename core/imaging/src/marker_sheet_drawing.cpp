// The marker sheet's shapes (D-IMAGING-4, D-SHEET-QT-1), in the places calcMarkerSheetLayout
// gives: a header stating the dictionary and the marker size; per marker its cells from
// OpenCV's dictionary, a dashed cut line round its white margin, an arrow on its left along
// the marker's printed y axis (the way it points on the body, distally, D-IMAGING-1), its id
// and segment under it; a 100 mm scale bar at the foot of the page to check the print.

#include "exo/imaging/marker_sheet_drawing.hpp"

#include <array>

#include "cv_imaging.hpp"
#include "exo/common/format.hpp"

namespace exo::imaging {
namespace {

std::string roleText(int id, const MarkerSetup& setup) {
  static const char* toward[] = {"toward the hips", "toward the elbow", "toward the wrist"};
  for (int i = 0; i < kMarkedSegmentCount; ++i)
    if (setup.ids[static_cast<std::size_t>(i)] == id) return std::string("arrow ") + toward[i];
  return "arrow toward the distal end";
}

SheetMarker makeMarker(const std::string& dictionary, const MarkerPlacement& m, double side_m) {
  const cv::Mat cells = getMarkerCells(dictionary, m.id);
  SheetMarker out;
  out.id = m.id;
  out.x_m = m.x_m;
  out.y_m = m.y_m;
  out.side_m = side_m;
  out.cells = cells.rows;
  for (int r = 0; r < cells.rows; ++r)
    for (int c = 0; c < cells.cols; ++c) out.black.push_back(cells.at<uchar>(r, c) < 128 ? 1 : 0);
  return out;
}

void addHeader(MarkerSheetDrawing& d, const MarkerSheetSpec& spec, const MarkerSheetLayout& L) {
  const double x = L.margin_m, top = L.margin_m;
  const std::string& dict = findMarkerDictionary(spec.dictionary).name;
  d.texts.push_back({x, top + 0.005, "Exo Studio ArUco markers - " + dict, 14, true});
  d.texts.push_back({x, top + 0.012,
                     "Marker size " + formatNumber(L.marker_m * 1000.0, 4) +
                         " mm (edge of the black square). Print at 100 % / actual size, no fit "
                         "to page.",
                     10, false});
  d.texts.push_back({x, top + 0.018,
                     "Stick each marker flat on the side of its segment that faces the camera, "
                     "arrow along the segment",
                     9, false});
  d.texts.push_back({x, top + 0.0225,
                     "pointing away from the shoulder (trunk: toward the hips). Cut on the "
                     "dashed line: keep the white margin.",
                     9, false});
}

void addMarker(MarkerSheetDrawing& d, const MarkerSheetSpec& spec, const MarkerSheetLayout& L,
               const MarkerPlacement& m) {
  const double s = L.marker_m, mc = L.cut_margin_m;
  d.markers.push_back(makeMarker(spec.dictionary, m, s));
  const double x0 = m.x_m - mc, y0 = m.y_m - mc, x1 = m.x_m + s + mc, y1 = m.y_m + s + mc;
  constexpr double kCutWidth = 0.0002, kCutGrey = 0.6, kDash = 0.001;
  for (const auto& [xa, ya, xb, yb] : {std::array{x0, y0, x1, y0}, std::array{x1, y0, x1, y1},
                                       std::array{x1, y1, x0, y1}, std::array{x0, y1, x0, y0}})
    d.lines.push_back({xa, ya, xb, yb, kCutWidth, kCutGrey, kDash});
  const double ax = m.x_m - 0.5 * mc;  // arrow along the printed y axis, inside the margin
  const double tip = m.y_m + 0.9 * s, head = tip - 0.004;
  d.lines.push_back({ax, m.y_m + 0.1 * s, ax, head, 0.0006, 0.0, 0.0});
  d.triangles.push_back({{ax - 0.0018, head}, {ax + 0.0018, head}, {ax, tip}});
  d.texts.push_back({m.x_m, y1 + 0.004, m.label, 8, true});
  d.texts.push_back({m.x_m, y1 + 0.008, roleText(m.id, spec.setup), 7, false});
}

void addScaleBar(MarkerSheetDrawing& d, const MarkerSheetLayout& L) {
  const double x = L.margin_m, by = L.page_height_m - L.margin_m - 0.006;
  d.lines.push_back({x, by, x + 0.100, by, 0.0004, 0.0, 0.0});
  for (int i = 0; i <= 10; ++i) {
    const double tx = x + 0.010 * i;
    d.lines.push_back({tx, by, tx, by - (i % 5 == 0 ? 0.004 : 0.002), 0.0003, 0.0, 0.0});
  }
  d.texts.push_back({x + 0.104, by, "100 mm: measure this bar to check the print scale", 8, false});
}

}  // namespace

MarkerSheetDrawing calcMarkerSheetDrawing(const MarkerSheetSpec& spec) {
  const MarkerSheetLayout L = calcMarkerSheetLayout(spec);
  MarkerSheetDrawing d;
  d.page_width_m = L.page_width_m;
  d.page_height_m = L.page_height_m;
  d.margin_m = L.margin_m;
  d.title = "Exo Studio ArUco markers, " + findMarkerDictionary(spec.dictionary).name + ", " +
            formatNumber(L.marker_m * 1000.0) + " mm";
  addHeader(d, spec, L);
  for (const MarkerPlacement& m : L.markers) addMarker(d, spec, L, m);
  addScaleBar(d, L);
  return d;
}

}  // namespace exo::imaging
