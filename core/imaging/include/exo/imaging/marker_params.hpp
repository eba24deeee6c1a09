#pragma once
// Metadata of the printed marker size: the one source of truth for the marker sheet's accepted
// range (calcMarkerSheetLayout checks against it) and for the studio's size editor.

#include "exo/common/param.hpp"

namespace exo::imaging {

/// Key "marker_m": edge of a marker's black square as printed (m, shown in mm), 10-180 mm
/// (180 mm is the largest that still fits an A4 page with its margins and label).
const ParamMeta& markerSizeParam();

}  // namespace exo::imaging
