#pragma once
// A drawing of the pulley/wire generator at one arm angle, made by the code from the same
// RopeState the torque is computed from: pulleys, joint bar, rail, arm link, the rope with its
// tangent points and wrap arcs, and labels for alpha, beta, theta, r1, r2, r3 and L_exo.
// Plain SVG text (no fonts or scripts needed); write it with writeFileAtomic.

#include <string>

#include "exo/torque/pulley_geometry.hpp"

namespace exo::torque {

/// What is written in the drawing's caption besides the geometry.
struct SvgCaption {
  std::string title;         ///< e.g. the preset's name
  double torque_Nm = 0.0;    ///< tau at this angle
  double extension_m = 0.0;  ///< spring extension dL at this angle
  bool show_values = false;  ///< print torque and extension
};

/// The SVG document (UTF-8 text) of geometry `g` at flexion `theta_rad`. Throws
/// std::invalid_argument when the rope path does not exist at that angle (the message names it).
std::string renderPulleySvg(const PulleyGeometry& g, double theta_rad, const SvgCaption& caption);

}  // namespace exo::torque
