#pragma once
// The mechanism drawing (mechanism_drawing.hpp) written as SVG: the same shapes the studio's
// mechanism view paints, at a fixed scale, with the drawing's caption below it. Plain SVG text
// (no fonts, scripts or markers needed); write it with writeFileAtomic.

#include <string>

#include "exo/torque/mechanism_drawing.hpp"

namespace exo::torque {

/// Scale of the SVG drawing: pixels per millimetre of the mechanism.
inline constexpr double kSvgPxPerMm = 7.0;

/// The SVG document (UTF-8 text) of `d`. Throws std::invalid_argument with d.invalid_reason
/// when the drawing is invalid.
std::string renderDrawingSvg(const MechanismDrawing& d);

/// The SVG class of an ink ("rope", "pulley", ...), also the widget's name for it.
const char* inkName(Ink ink);

}  // namespace exo::torque
