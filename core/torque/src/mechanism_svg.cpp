// SVG drawing of the pulley/wire generator (see mechanism_svg.hpp). Everything drawn comes from
// calcRopeState, so the picture shows exactly the geometry the torque is computed from.
// Drawing frame: millimetres of the torso frame scaled by kScale pixels, y flipped for SVG.

#include "exo/torque/mechanism_svg.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "exo/common/format.hpp"
#include "exo/common/units.hpp"

namespace exo::torque {
namespace {

constexpr double kScale = 8.0;   // px per mm
constexpr double kXMin = -68.0;  // mm, drawing window
constexpr double kXMax = 46.0;
constexpr double kYMin = -66.0;
constexpr double kYMax = 44.0;
constexpr double kCaption = 96.0;  // px below the drawing

struct Px {
  double x, y;
};

Px toPx(Vec2 p_m) {
  return {(p_m.x * 1000.0 - kXMin) * kScale, (kYMax - p_m.y * 1000.0) * kScale};
}

std::string num(double v) {
  return formatFixed(v, 2);
}
std::string pt(Vec2 p_m) {
  const Px q = toPx(p_m);
  return num(q.x) + " " + num(q.y);
}
Vec2 polar(double r_m, double ang) {
  return {r_m * std::cos(ang), r_m * std::sin(ang)};
}
Vec2 add(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}

/// SVG arc command to `to` on a circle of radius r_m, turning `angle` rad counter-clockwise
/// (positive) or clockwise (negative) in the torso frame. y is flipped, so counter-clockwise
/// in the torso frame is counter-clockwise on screen too: sweep-flag 0.
std::string arcTo(double r_m, double angle, Vec2 to) {
  const double r_px = r_m * 1000.0 * kScale;
  const int large = std::abs(angle) > kPi ? 1 : 0;
  const int sweep = angle > 0.0 ? 0 : 1;
  return " A " + num(r_px) + " " + num(r_px) + " 0 " + std::to_string(large) + " " +
         std::to_string(sweep) + " " + pt(to);
}

std::string text(Vec2 at_m, const std::string& s, const std::string& style = "") {
  const Px q = toPx(at_m);
  return "<text x=\"" + num(q.x) + "\" y=\"" + num(q.y) + "\"" +
         (style.empty() ? "" : " " + style) + ">" + s + "</text>\n";
}

std::string line(Vec2 a, Vec2 b, const std::string& cls) {
  const Px p = toPx(a), q = toPx(b);
  return "<line class=\"" + cls + "\" x1=\"" + num(p.x) + "\" y1=\"" + num(p.y) + "\" x2=\"" +
         num(q.x) + "\" y2=\"" + num(q.y) + "\"/>\n";
}

std::string circle(Vec2 c, double r_m, const std::string& cls) {
  const Px p = toPx(c);
  return "<circle class=\"" + cls + "\" cx=\"" + num(p.x) + "\" cy=\"" + num(p.y) + "\" r=\"" +
         num(r_m * 1000.0 * kScale) + "\"/>\n";
}

std::string dot(Vec2 c) {
  return circle(c, 0.00045, "tp");
}

/// An angle mark of radius r_m about `c` from polar angle a0 to a1 (counter-clockwise if
/// a1 > a0), with a label at its middle.
std::string angleMark(Vec2 c, double r_m, double a0, double a1, const std::string& label,
                      double label_r_m) {
  std::string s = "<path class=\"ang\" d=\"M " + pt(add(c, polar(r_m, a0))) +
                  arcTo(r_m, a1 - a0, add(c, polar(r_m, a1))) + "\"/>\n";
  s += text(add(c, polar(label_r_m, 0.5 * (a0 + a1))), label,
            "class=\"lbl\" text-anchor=\"middle\"");
  return s;
}

std::string deg(double rad) {
  return formatNumber(radToDeg(rad), 4) + "\u00b0";
}
std::string mmText(double m) {
  return formatNumber(m * 1000.0, 3) + " mm";
}

}  // namespace

std::string renderPulleySvg(const PulleyGeometry& g, double theta_rad, const SvgCaption& caption) {
  const RopeState st = calcRopeState(g, theta_rad);
  if (!st.valid())
    throw std::invalid_argument("no rope path at theta = " + deg(theta_rad) + ": " +
                                st.invalid_reason);
  const double width = (kXMax - kXMin) * kScale;
  const double height = (kYMax - kYMin) * kScale + kCaption;
  const Vec2 o{0.0, 0.0};
  const double R = g.radius;
  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height) << "\">\n"
      << "<style>\n"
      << "text{font-family:'DejaVu Sans',Arial,sans-serif;font-size:15px;fill:#222}\n"
      << ".lbl{font-size:15px;fill:#1a4f9c}\n"
      << ".cap{font-size:16px}\n"
      << ".rail{stroke:#888;stroke-width:7;stroke-linecap:round}\n"
      << ".arm{stroke:#8a5a2b;stroke-width:9;stroke-linecap:round;opacity:0.55}\n"
      << ".pulley{fill:#e6eef7;stroke:#33567a;stroke-width:2}\n"
      << ".bar{fill:#bbb;stroke:#444;stroke-width:2}\n"
      << ".ctr{fill:#33567a}\n"
      << ".rope{fill:none;stroke:#c0392b;stroke-width:3;stroke-linejoin:round}\n"
      << ".tp{fill:#000}\n"
      << ".ref{stroke:#1a4f9c;stroke-width:1.2;stroke-dasharray:6 4;fill:none}\n"
      << ".dim{stroke:#1a4f9c;stroke-width:1.2;fill:none}\n"
      << ".ang{stroke:#1a4f9c;stroke-width:1.5;fill:none}\n"
      << ".lexo{stroke:#117a37;stroke-width:2;stroke-dasharray:4 3}\n"
      << "</style>\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << num(width) << "\" height=\"" << num(height)
      << "\" fill=\"#fff\"/>\n";

  // Shell: guide rail, joint bar; arm: link and pulley 2's mounting radius.
  const double rail_top = std::max(st.pulley3.y, st.pulley4.y) + R + 0.006;
  const double rail_bottom = std::min(st.pulley3.y, st.pulley4.y) - R - 0.006;
  svg << line({-g.r2, rail_bottom}, {-g.r2, rail_top}, "rail");
  svg << text({-g.r2 - 0.004, rail_top + 0.002}, "guide rail", "text-anchor=\"end\"");
  const double arm_dir = theta_rad - kPi / 2.0;
  svg << line(o, polar(0.040, arm_dir), "arm");
  svg << text(polar(0.043, arm_dir), "arm", "text-anchor=\"middle\"");
  svg << line(o, st.pulley2, "dim");
  svg << text(add(polar(0.5 * g.r1, calcPulley2Angle(g, theta_rad)),
                  polar(0.003, calcPulley2Angle(g, theta_rad) + kPi / 2)),
              "r1", "class=\"lbl\" text-anchor=\"middle\"");

  // theta: from the hanging direction to the arm.
  svg << line(o, polar(0.030, -kPi / 2.0), "ref");
  svg << angleMark(o, 0.009, -kPi / 2.0, arm_dir, "\u03b8 = " + deg(theta_rad), 0.016);
  // alpha: from the hole pattern's zero line back to pulley 2.
  const double psi2 = calcPulley2Angle(g, theta_rad);
  svg << line(o, polar(0.040, psi2 + g.alpha), "ref");
  const std::string alpha_mark =
      angleMark(o, 0.013, psi2, psi2 + g.alpha, "\u03b1 = " + deg(g.alpha), 0.034);
  // beta: from the horizontal through O to pulley 3.
  svg << line(o, {-g.r2, 0.0}, "ref");
  svg << line(o, st.pulley3, "ref");
  const double a3 = std::atan2(st.pulley3.y, st.pulley3.x);
  const double a3u = a3 < 0.0 ? a3 + 2.0 * kPi : a3;
  std::string beta_mark = angleMark(o, 0.020, std::min(kPi, a3u), std::max(kPi, a3u), "", 0.0);
  beta_mark += text(add(polar(0.020, 0.5 * (kPi + a3u)), {0.0, 0.003}), "\u03b2 = " + deg(g.beta),
                    "class=\"lbl\" text-anchor=\"middle\"");
  // r2: dimension line from O to the rail, below the drawing.
  const double ydim = -0.057;
  svg << line({0.0, ydim}, {-g.r2, ydim}, "dim")
      << line({0.0, ydim - 0.002}, {0.0, ydim + 0.002}, "dim")
      << line({-g.r2, ydim - 0.002}, {-g.r2, ydim + 0.002}, "dim") << line(o, {0.0, ydim}, "ref");
  svg << text({-0.5 * g.r2, ydim - 0.0045}, "r2 = " + mmText(g.r2),
              "class=\"lbl\" text-anchor=\"middle\"");

  // Circles.
  svg << circle(o, g.r3, "bar");
  svg << text({0.0035, -0.0075}, "r3", "class=\"lbl\"");
  for (const auto& [c, name] :
       {std::pair{st.pulley2, "2"}, std::pair{st.pulley3, "3"}, std::pair{st.pulley4, "4"}}) {
    svg << circle(c, R, "pulley") << circle(c, 0.0008, "ctr");
    svg << text(add(c, {0.0, -0.0015}), name, "text-anchor=\"middle\" dy=\"0.9em\"");
  }
  svg << text(add(st.pulley2, polar(R + 0.0045, psi2)), "pulley 2", "text-anchor=\"middle\"");
  svg << alpha_mark << beta_mark;

  // Rope from A' to B': wrap on pulley 2 (clockwise), bar (phase I), pulley 3, to pulley 4.
  std::string d = "M " + pt(st.anchor) + arcTo(R, -st.wrap2_rad, st.leave2);
  if (st.on_bar) {
    d += " L " + pt(st.bar_in) + arcTo(g.r3, st.wrap_bar_rad, st.bar_out);
  }
  d += " L " + pt(st.enter3) + arcTo(R, st.wrap3_rad, st.leave3) + " L " + pt(st.enter4);
  svg << "<path class=\"rope\" d=\"" << d << "\"/>\n";
  // The rope goes on round pulley 4 to the spring group.
  const Vec2 spring_end = add(st.pulley4, {g.exit == RopeExit::GuidePulley ? -R : R, -0.012});
  svg << line(st.enter4, spring_end, "ref");
  svg << text(add(spring_end, {0.0, -0.003}), "to spring group", "text-anchor=\"middle\"");
  for (Vec2 p : {st.anchor, st.leave2, st.enter3, st.leave3, st.enter4}) svg << dot(p);
  if (st.on_bar) svg << dot(st.bar_in) << dot(st.bar_out);
  svg << text(add(st.anchor,
                  polar(0.003, std::atan2(st.anchor.y - st.pulley2.y, st.anchor.x - st.pulley2.x))),
              "A\u2032", "text-anchor=\"middle\"");
  {
    // B' label outside pulley 4, along its radius through B'.
    const double a4 = std::atan2(st.enter4.y - st.pulley4.y, st.enter4.x - st.pulley4.x);
    svg << text(add(st.pulley4, polar(R + 0.0035, a4)), "B\u2032", "text-anchor=\"middle\"");
  }

  // L_exo: perpendicular from O to the rope leaving pulley 2.
  const Vec2 from = st.leave2;
  const Vec2 to = st.on_bar ? st.bar_in : st.enter3;
  Vec2 w{to.x - from.x, to.y - from.y};
  const double wl = std::sqrt(w.x * w.x + w.y * w.y);
  if (wl > 0.0) w = {w.x / wl, w.y / wl};
  const double along = from.x * w.x + from.y * w.y;
  const Vec2 foot{from.x - along * w.x, from.y - along * w.y};
  svg << line(o, foot, "lexo");
  svg << text({-0.004, -0.0085}, "L_exo = " + mmText(st.moment_arm_m),
              "text-anchor=\"end\" style=\"fill:#117a37\"");

  // Caption.
  const double y0 = (kYMax - kYMin) * kScale + 26.0;
  std::ostringstream cap;
  cap << (caption.title.empty() ? std::string("Pulley/wire generator") : caption.title)
      << " at \u03b8 = " << deg(theta_rad) << "   phase "
      << (st.on_bar ? "I (rope on the joint bar)" : "II (rope off the bar)");
  svg << "<text class=\"cap\" x=\"16\" y=\"" << num(y0) << "\">" << cap.str() << "</text>\n";
  std::ostringstream cap2;
  cap2 << "r1 = " << mmText(g.r1) << ", r2 = " << mmText(g.r2) << ", r3 = " << mmText(g.r3)
       << ", pulley radius " << mmText(R) << ", \u03b1 = " << deg(g.alpha)
       << ", \u03b2 = " << deg(g.beta) << ", L_A\u2032B\u2032 = " << mmText(st.length_m);
  svg << "<text class=\"cap\" x=\"16\" y=\"" << num(y0 + 24.0) << "\">" << cap2.str()
      << "</text>\n";
  if (caption.show_values) {
    std::ostringstream cap3;
    cap3 << "L_exo = " << mmText(st.moment_arm_m)
         << ", spring extension \u0394L = " << mmText(caption.extension_m)
         << ", \u03c4 = " << formatFixed(caption.torque_Nm, 2) << " N m";
    svg << "<text class=\"cap\" x=\"16\" y=\"" << num(y0 + 48.0) << "\">" << cap3.str()
        << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace exo::torque
