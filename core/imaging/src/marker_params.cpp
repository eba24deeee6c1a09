#include "exo/imaging/marker_params.hpp"

namespace exo::imaging {

// docs/decisions.md D-STUDIO-MEASURE-5: the sheet's range, also the studio's editor.
const ParamMeta& markerSizeParam() {
  static const ParamMeta meta{
      "marker_m", "Marker size",
      "s",        units::millimetre(),
      0.050,      0.010,
      0.180,      0.001,
      0,          "Edge of the black square as printed (check the sheet's 100 mm bar)"};
  return meta;
}

}  // namespace exo::imaging
