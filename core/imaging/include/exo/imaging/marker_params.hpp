#pragma once
// Metadata of the printed marker size: the one source of truth for the marker sheet's accepted
// range (calcMarkerSheetLayout checks against it) and for the studio's size editor.

#include "exo/common/param.hpp"

namespace exo::imaging {

/// Key "marker_m": edge of a marker's black square as printed (m, shown in mm), 10-180 mm.
/// Whether a size fits the A4 page also depends on the dictionary's cut margin (one cell):
/// one 4x4 marker fits up to 135 mm; beyond that the layout's error says how many fit.
const ParamMeta& markerSizeParam();

}  // namespace exo::imaging
