// The mechanism drawing (mechanism_drawing.hpp): the shared helpers and the dispatch to the
// device builders. The torque, the extension and the state written in the caption come from the
// mechanism's own curve at the angle; every shape from the device's geometry functions.

#include "exo/torque/mechanism_drawing.hpp"

#include <algorithm>
#include <cmath>

#include "drawing_builder.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/mechanism_info.hpp"
#include "exo/torque/pulley.hpp"

namespace exo::torque {
namespace drawing {

Vec2 polar(double r_m, double angle_rad) {
  return {r_m * std::cos(angle_rad), r_m * std::sin(angle_rad)};
}
double angleOf(Vec2 v) {
  return std::atan2(v.y, v.x);
}
double length(Vec2 v) {
  return std::hypot(v.x, v.y);
}
Vec2 footOnLine(Vec2 p, Vec2 a, Vec2 dir) {
  const double l = length(dir);
  const Vec2 u = (1.0 / l) * dir;
  const Vec2 ap = p - a;
  return a + (ap.x * u.x + ap.y * u.y) * u;
}

std::string mmText(double m) {
  return formatNumber(m * 1000.0, 3) + " mm";
}
std::string degText(double rad) {
  return formatNumber(radToDeg(rad), 4) + "\u00b0";
}

void appendArc(std::vector<Vec2>& pts, Vec2 c, double r, double a0, double sweep, Vec2 end) {
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / degToRad(3.0))));
  for (int i = 1; i < n; ++i) pts.push_back(c + polar(r, a0 + sweep * i / n));
  pts.push_back(end);
}

std::vector<Vec2> zigzag(Vec2 a, Vec2 b, double width_m, int coils) {
  const Vec2 ab = b - a;
  const double len = length(ab);
  std::vector<Vec2> pts{a};
  if (len <= 0.0) return {a, b};
  const Vec2 u = (1.0 / len) * ab;
  const Vec2 n{-u.y, u.x};
  const double lead = std::min(0.1 * len, 0.002);
  const Vec2 s = a + lead * u;
  const Vec2 e = b - lead * u;
  pts.push_back(s);
  const int half_turns = 2 * coils;
  for (int i = 0; i < half_turns; ++i) {
    const double f = (i + 0.5) / half_turns;
    const double side = i % 2 == 0 ? 0.5 : -0.5;
    pts.push_back(s + f * (e - s) + side * width_m * n);
  }
  pts.push_back(e);
  pts.push_back(b);
  return pts;
}

Shape& Builder::line(Vec2 a, Vec2 b, Ink ink, const std::string& role) {
  return polyline({a, b}, ink, role);
}
Shape& Builder::polyline(std::vector<Vec2> pts, Ink ink, const std::string& role) {
  Shape s;
  s.kind = ShapeKind::Polyline;
  s.ink = ink;
  s.points = std::move(pts);
  s.role = role;
  d_.shapes.push_back(std::move(s));
  return d_.shapes.back();
}
Shape& Builder::circle(Vec2 c, double r_m, Ink ink, const std::string& role) {
  Shape s;
  s.kind = ShapeKind::Circle;
  s.ink = ink;
  s.points = {c};
  s.radius_m = r_m;
  s.role = role;
  d_.shapes.push_back(std::move(s));
  return d_.shapes.back();
}
Shape& Builder::dimension(Vec2 a, Vec2 b, Ink ink, const std::string& role) {
  Shape s;
  s.kind = ShapeKind::Dimension;
  s.ink = ink;
  s.points = {a, b};
  s.role = role;
  d_.shapes.push_back(std::move(s));
  return d_.shapes.back();
}
Shape& Builder::text(Vec2 at, const std::string& str, TextAnchor anchor, Ink ink, bool detail) {
  Shape s;
  s.kind = ShapeKind::Text;
  s.ink = ink;
  s.points = {at};
  s.text = str;
  s.anchor = anchor;
  s.detail = detail;
  d_.shapes.push_back(std::move(s));
  return d_.shapes.back();
}
void Builder::angleMark(Vec2 c, double r, double a0, double a1, const std::string& label,
                        double label_r, const std::string& role) {
  std::vector<Vec2> pts{c + polar(r, a0)};
  appendArc(pts, c, r, a0, a1 - a0, c + polar(r, a1));
  polyline(std::move(pts), Ink::Angle, role);
  if (!label.empty()) text(c + polar(label_r, 0.5 * (a0 + a1)), label);
}

void fitFrame(MechanismDrawing& d, const std::vector<Vec2>& extra, double margin_m) {
  Vec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
  const auto take = [&](Vec2 p, double r) {
    lo = {std::min(lo.x, p.x - r), std::min(lo.y, p.y - r)};
    hi = {std::max(hi.x, p.x + r), std::max(hi.y, p.y + r)};
  };
  for (const Shape& s : d.shapes) {
    if (s.kind == ShapeKind::Text) continue;
    for (Vec2 p : s.points) take(p, s.kind == ShapeKind::Circle ? s.radius_m : 0.0);
  }
  for (Vec2 p : extra) take(p, 0.0);
  d.frame_min = {lo.x - margin_m, lo.y - margin_m};
  d.frame_max = {hi.x + margin_m, hi.y + margin_m};
}

}  // namespace drawing

const Shape* MechanismDrawing::find(const std::string& role) const {
  for (const Shape& s : shapes)
    if (s.role == role) return &s;
  return nullptr;
}

double calcShapeLength(const Shape& s) {
  double len = 0.0;
  for (std::size_t i = 1; i < s.points.size(); ++i)
    len += drawing::length(drawing::operator-(s.points[i], s.points[i - 1]));
  return len;
}

MechanismDrawing buildMechanismDrawing(const Mechanism& mech, const ParamValues& p,
                                       double theta_rad, const std::string& title) {
  MechanismDrawing d;
  d.mechanism = mech.id();
  d.title = title.empty() ? mech.title() : title;
  d.theta_rad = theta_rad;
  if (!std::isfinite(theta_rad) || theta_rad < 0.0 || theta_rad > kPi) {
    d.invalid_reason = "the arm angle theta = " + formatNumber(radToDeg(theta_rad)) +
                       " deg is outside 0 to 180 deg";
    return d;
  }
  d.invalid_reason = mech.findParamsProblem(p);
  if (!d.valid()) return d;
  // The caption's torque and extension are the curve's: the numbers the plot shows.
  std::vector<double> grid = makeUniformGrid(91);  // 2 deg: the extension's range for the frame
  grid.push_back(theta_rad);
  const Curve c = mech.calcCurve(p, grid);
  if (!c.valid()) {
    d.invalid_reason = c.invalid_reason;
    return d;
  }
  d.torque_Nm = c.torque_Nm.back();
  const DrawingKind kind = mechanismInfo(d.mechanism).drawing;
  if (kind == DrawingKind::None) {
    d.invalid_reason = "no drawing for mechanism " + d.mechanism;
    return d;
  }
  const double k = p[mech.indexOf("k")];
  const auto extension = [k](double energy) { return std::sqrt(2.0 * energy / k); };
  double ext_max = 0.0;
  for (double e : c.energy_J) ext_max = std::max(ext_max, extension(e));
  if (kind == DrawingKind::Rope || kind == DrawingKind::RopeWithMotor)
    drawing::buildRopeDrawing(d, p, extension(c.energy_J.back()), ext_max,
                              kind == DrawingKind::RopeWithMotor);
  else
    drawing::buildSpringCamDrawing(d, p, kind == DrawingKind::SpringCamPaper);
  if (!d.valid()) d.shapes.clear();
  return d;
}

}  // namespace exo::torque
