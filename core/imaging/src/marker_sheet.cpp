// The marker sheet's layout (D-IMAGING-4).
//
// On A4 (210 x 297 mm) or Letter (215.9 x 279.4 mm), 15 mm margins: a header (dictionary,
// marker size, how to stick the markers), then the markers in rows, each in a cell holding the
// black square, a white margin one marker cell wide (at least 9 mm: the detector's quiet zone
// and room for the arrow) out to a dashed cut line, and two label lines under it; then a
// footer with the 100 mm scale bar. What is drawn in these places: marker_sheet_drawing.cpp.

#include "exo/imaging/marker_sheet.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/imaging/marker_params.hpp"

namespace exo::imaging {
namespace {

constexpr double kMargin = 0.015, kHeader = 0.040, kFooter = 0.025;
constexpr double kArrowSpace = 0.009;  // left of each marker
constexpr double kLabelSpace = 0.012;  // under each marker
constexpr double kGap = 0.008;

}  // namespace

MarkerSheetLayout calcMarkerSheetLayout(const MarkerSheetSpec& spec) {
  const DictionaryInfo& dict = findMarkerDictionary(spec.dictionary);
  const ParamMeta& size = markerSizeParam();  // one source of truth for the range
  requireInRange("Marker size", "size_mm", spec.marker_m * 1000.0,
                 size.unit.toDisplay(size.min_value), size.unit.toDisplay(size.max_value), "mm");
  if (spec.ids.empty()) throw InputError("ids", "Marker ids (ids) are empty: give at least one id");
  for (std::size_t i = 0; i < spec.ids.size(); ++i) {
    requireInRange("Marker id", "ids", spec.ids[i], 0, dict.size - 1, "");
    if (std::find(spec.ids.begin(), spec.ids.begin() + static_cast<std::ptrdiff_t>(i),
                  spec.ids[i]) != spec.ids.begin() + static_cast<std::ptrdiff_t>(i))
      throw InputError("ids",
                       "Marker ids (ids): id " + std::to_string(spec.ids[i]) + " is listed twice");
  }
  MarkerSheetLayout L;
  L.page = spec.page;
  L.page_width_m = pageDimensions(spec.page).width_m;
  L.page_height_m = pageDimensions(spec.page).height_m;
  L.margin_m = kMargin;
  L.marker_m = spec.marker_m;
  L.cells = dict.bits + 2;
  L.cut_margin_m = std::max(spec.marker_m / L.cells, kArrowSpace);
  const double mc = L.cut_margin_m;
  const double cell_w = spec.marker_m + 2 * mc + kGap;
  const double cell_h = spec.marker_m + 2 * mc + kLabelSpace + kGap;
  const double usable_w = L.page_width_m - 2 * kMargin,
               usable_h = L.page_height_m - 2 * kMargin - kHeader - kFooter;
  const int cols = static_cast<int>(std::floor((usable_w + kGap) / cell_w));
  const int rows = static_cast<int>(std::floor((usable_h + kGap) / cell_h));
  const auto fit = static_cast<std::size_t>(std::max(0, cols) * std::max(0, rows));
  if (spec.ids.size() > fit)
    throw InputError("ids", std::to_string(spec.ids.size()) + " markers of " +
                                formatNumber(spec.marker_m * 1000.0) + " mm do not fit one " +
                                toLabel(spec.page) + " page: " + std::to_string(fit) +
                                " do; give fewer ids or a smaller marker size");
  for (std::size_t i = 0; i < spec.ids.size(); ++i) {
    const auto col = static_cast<double>(static_cast<int>(i) % cols);
    const auto row = static_cast<double>(static_cast<int>(i) / cols);
    MarkerPlacement p;
    p.id = spec.ids[i];
    p.x_m = kMargin + col * cell_w + mc;
    p.y_m = kMargin + kHeader + row * cell_h + mc;
    p.label = "id " + std::to_string(p.id);
    for (int k = 0; k < kMarkedSegmentCount; ++k)
      if (spec.setup.ids[static_cast<std::size_t>(k)] == p.id)
        p.label += " - " + toLabel(static_cast<MarkedSegment>(k));
    L.markers.push_back(p);
  }
  return L;
}

}  // namespace exo::imaging
