#pragma once
// One drawing of a torque generator at one arm angle, as a list of primitives in metres in the
// mechanism's plane, built from the same geometry the torque is computed from (calcRopeState for
// the pulley and motorised generators, calcCamPose for the spring-cam). It is the only place a
// drawing's geometry is made: widgets::MechanismView paints it with QPainter and
// renderDrawingSvg (mechanism_svg.hpp) writes it as SVG (exostudio-cli mechanism-svg).
//
// Frames: rope generators in the torso frame of pulley_geometry.hpp (origin the F/E joint O,
// x forward, y up); the spring-cam in the cam frame of spring_cam.hpp (origin the cam axis O_1,
// x right, y up), with the shoulder hinge drawn beside the cam (docs/decisions.md D-MECHVIEW-2).
// Renderers flip y and choose colours, line widths and font sizes by Ink; text sizes are in
// screen units, so labels stay legible at any scale.

#include <string>
#include <vector>

#include "exo/torque/mechanism.hpp"
#include "exo/torque/vec2.hpp"

namespace exo::torque {

/// What a shape shows; a renderer picks colour, width and dash from it.
enum class Ink {
  Shell,      ///< fixed structure: guide rail, housing, roller axles
  Link,       ///< the arm link
  Pulley,     ///< pulleys and rollers (filled)
  Bar,        ///< the F/E joint bar, the cam disc (filled)
  Centre,     ///< a centre or axis dot (filled)
  Rope,       ///< the rope or cable under tension
  Bowden,     ///< the Bowden cable's sheath (schematic)
  Spring,     ///< the spring
  Point,      ///< a tangent or anchor point (filled dot)
  Reference,  ///< a dashed reference line
  Dimension,  ///< a dimension line with arrowheads
  Angle,      ///< an angle mark
  ForceArm,   ///< the force arm (the moment arm of the spring's pull)
  Label,      ///< a label of a dimension or part
  Note,       ///< plain text
};

enum class ShapeKind {
  Polyline,   ///< points: vertices in order (arcs come sampled, their ends exact)
  Circle,     ///< points[0]: centre; radius_m
  Dimension,  ///< points[0] to points[1], arrowheads at both ends
  Text,       ///< points[0]: the anchor point of `text`
};

enum class TextAnchor { Start, Middle, End };

struct Shape {
  ShapeKind kind = ShapeKind::Polyline;
  Ink ink = Ink::Note;
  std::vector<Vec2> points;  ///< m, in the drawing's frame (see ShapeKind)
  double radius_m = 0.0;     ///< Circle only
  std::string text;          ///< Text only (UTF-8)
  TextAnchor anchor = TextAnchor::Middle;
  /// Text only: drawn this many text lines below its point (labels stacked at any scale).
  int line_offset = 0;
  /// What it is, e.g. "rope", "pulley2", "force_arm", "spring", "spring_extension"; tests find
  /// shapes by it and the SVG writes it as the element's id. Empty for decorations.
  std::string role;
  /// A detail label a renderer may leave out when the drawing is small (a few px per mm).
  bool detail = false;
};

struct MechanismDrawing {
  std::string mechanism;  ///< the Mechanism's id
  std::string title;      ///< what the caption calls it (the preset's title, or the mechanism's)
  double theta_rad = 0.0;
  /// The mechanism's extent over the whole 0-180 deg range (m): fixed while the angle changes,
  /// so a view fitted to it does not jump.
  Vec2 frame_min, frame_max;
  std::vector<Shape> shapes;   ///< in painting order
  double torque_Nm = 0.0;      ///< the mechanism's curve at theta
  double extension_m = 0.0;    ///< spring extension (rope) or compression (spring-cam), drawn
  double force_arm_m = 0.0;    ///< the force arm drawn as "force_arm" (L_exo, or r_1 of the cam)
  std::string force_arm_name;  ///< "L_exo" or "r_1"
  int phase = 0;               ///< rope generators: 1 rope on the joint bar, 2 off it; else 0
  std::string state;           ///< e.g. "phase II (rope off the bar)", "spring compressed"
  /// Lines under the drawing: the angle, torque, extension, force arm and state; the design.
  std::vector<std::string> caption;
  /// Empty when drawn; otherwise why not (the geometry fails at theta): no shapes then.
  std::string invalid_reason;
  bool valid() const { return invalid_reason.empty(); }

  /// The first shape with this role, or nullptr.
  const Shape* find(const std::string& role) const;
};

/// The drawing of mechanism `mech` with parameters `p` (SI, params() order) at shoulder flexion
/// `theta_rad`; `title` names it in the caption (empty: the mechanism's title). Never throws for
/// a bad set: invalid_reason says why (the curve's or the geometry's reason).
MechanismDrawing buildMechanismDrawing(const Mechanism& mech, const ParamValues& p,
                                       double theta_rad, const std::string& title = {});

/// Length of a Dimension or total length of a Polyline (m).
double calcShapeLength(const Shape& s);

}  // namespace exo::torque
