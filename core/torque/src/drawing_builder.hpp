#pragma once
// Helpers the mechanism drawings are built with (mechanism_drawing.hpp): shapes appended to a
// MechanismDrawing, arcs sampled with exact end points, a spring's zigzag, and the per-device
// builders (rope_drawing.cpp, spring_cam_drawing.cpp). Private to core/torque.

#include <string>
#include <vector>

#include "exo/torque/mechanism_drawing.hpp"

namespace exo::torque::drawing {

inline Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator*(double s, Vec2 a) {
  return {s * a.x, s * a.y};
}
Vec2 polar(double r_m, double angle_rad);
double angleOf(Vec2 v);
double length(Vec2 v);
/// Foot of the perpendicular from `p` to the line through `a` with direction `dir` (any length).
Vec2 footOnLine(Vec2 p, Vec2 a, Vec2 dir);

/// "12.3 mm", "40°": the drawing's label formats.
std::string mmText(double m);
std::string degText(double rad);

/// Appends to `pts` the arc of radius r about c from polar angle a0 through `sweep` rad
/// (counter-clockwise when positive), sampled at most 3 deg apart, ending exactly at `end`
/// (the geometry's own point, so a tangent point is a vertex as computed). The start point is
/// not appended (the caller's last vertex is it).
void appendArc(std::vector<Vec2>& pts, Vec2 c, double r, double a0, double sweep, Vec2 end);

/// A coil spring from `a` to `b` as a zigzag of `coils` turns and `width` (m), with short
/// straight ends.
std::vector<Vec2> zigzag(Vec2 a, Vec2 b, double width_m, int coils);

/// Appends shapes to a drawing.
class Builder {
 public:
  explicit Builder(MechanismDrawing& d) : d_(d) {}
  Shape& line(Vec2 a, Vec2 b, Ink ink, const std::string& role = {});
  Shape& polyline(std::vector<Vec2> pts, Ink ink, const std::string& role = {});
  Shape& circle(Vec2 c, double r_m, Ink ink, const std::string& role = {});
  Shape& dimension(Vec2 a, Vec2 b, Ink ink, const std::string& role = {});
  Shape& text(Vec2 at, const std::string& s, TextAnchor anchor = TextAnchor::Middle,
              Ink ink = Ink::Label, bool detail = false);
  /// An angle mark of radius r about c from polar angle a0 to a1, labelled at label_r.
  void angleMark(Vec2 c, double r, double a0, double a1, const std::string& label, double label_r,
                 const std::string& role = {});

 private:
  MechanismDrawing& d_;
};

/// Sets d.frame_min/max to the box of every non-text shape and of `extra` points, with a margin.
void fitFrame(MechanismDrawing& d, const std::vector<Vec2>& extra, double margin_m);

/// The pulley (HIT-POSE) and motorised (HIT-SASE) generators: d has mechanism, title, theta and
/// torque set; `extension_m` is the spring extension at theta from the curve's energy and
/// `extension_max_m` its largest value over 0-180 deg; `motorised`: HIT-SASE's parameters and
/// drive. Sets invalid_reason on failure.
void buildRopeDrawing(MechanismDrawing& d, const ParamValues& p, double extension_m,
                      double extension_max_m, bool motorised);

/// The spring-cam (both variants; `paper` for spring_cam_paper).
void buildSpringCamDrawing(MechanismDrawing& d, const ParamValues& p, bool paper);

}  // namespace exo::torque::drawing
