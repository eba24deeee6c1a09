// SVG writer of the mechanism drawing (mechanism_svg.hpp). It renders the shapes as they are:
// no geometry is made here. Frame: millimetres of the drawing's frame scaled by kSvgPxPerMm,
// y flipped; text sizes are in px.

#include "exo/torque/mechanism_svg.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "exo/common/format.hpp"

namespace exo::torque {
namespace {

constexpr double kPad = 40.0;          // px around the frame (labels reach beyond it)
constexpr double kCaptionLine = 24.0;  // px per caption line
constexpr double kCharWidth = 8.8;     // px, average caption character at 16 px

struct Px {
  double x, y;
};

class Mapper {
 public:
  explicit Mapper(const MechanismDrawing& d) : d_(d) {}
  Px operator()(Vec2 p) const {
    return {kPad + (p.x - d_.frame_min.x) * 1000.0 * kSvgPxPerMm,
            kPad + (d_.frame_max.y - p.y) * 1000.0 * kSvgPxPerMm};
  }

 private:
  const MechanismDrawing& d_;
};

std::string num(double v) {
  return formatFixed(v, 2);
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else
      out += c;
  }
  return out;
}

std::string idAttr(const Shape& s) {
  return s.role.empty() ? std::string() : " id=\"" + s.role + "\"";
}

/// The two sides of an arrowhead at `tip` pointing away from `from` (px).
std::string arrowHead(Px from, Px tip) {
  const double dx = tip.x - from.x, dy = tip.y - from.y;
  const double l = std::hypot(dx, dy);
  if (l < 1e-9) return {};
  const double ux = dx / l, uy = dy / l;
  const double len = std::min(8.0, 0.45 * l), half = 0.4 * len;
  const Px a{tip.x - len * ux + half * uy, tip.y - len * uy - half * ux};
  const Px b{tip.x - len * ux - half * uy, tip.y - len * uy + half * ux};
  return "M " + num(a.x) + " " + num(a.y) + " L " + num(tip.x) + " " + num(tip.y) + " L " +
         num(b.x) + " " + num(b.y);
}

}  // namespace

const char* inkName(Ink ink) {
  switch (ink) {
    case Ink::Shell:
      return "shell";
    case Ink::Link:
      return "link";
    case Ink::Pulley:
      return "pulley";
    case Ink::Bar:
      return "bar";
    case Ink::Centre:
      return "centre";
    case Ink::Rope:
      return "rope";
    case Ink::Bowden:
      return "bowden";
    case Ink::Spring:
      return "spring";
    case Ink::Point:
      return "point";
    case Ink::Reference:
      return "ref";
    case Ink::Dimension:
      return "dim";
    case Ink::Angle:
      return "ang";
    case Ink::ForceArm:
      return "arm";
    case Ink::Label:
      return "lbl";
    case Ink::Note:
      return "note";
  }
  return "note";
}

std::string renderDrawingSvg(const MechanismDrawing& d) {
  if (!d.valid()) throw std::invalid_argument(d.invalid_reason);
  const Mapper at(d);
  const double frame_w = (d.frame_max.x - d.frame_min.x) * 1000.0 * kSvgPxPerMm + 2.0 * kPad;
  const double frame_h = (d.frame_max.y - d.frame_min.y) * 1000.0 * kSvgPxPerMm + 2.0 * kPad;
  std::size_t longest = 0;
  for (const auto& line : d.caption) longest = std::max(longest, line.size());
  const double width = std::max(frame_w, 32.0 + kCharWidth * static_cast<double>(longest) * 0.95);
  const double height = frame_h + kCaptionLine * static_cast<double>(d.caption.size()) + 16.0;
  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height) << "\">\n"
      << "<style>\n"
      << "text{font-family:'DejaVu Sans',Arial,sans-serif;font-size:15px;fill:#222}\n"
      << ".lbl{fill:#1a4f9c}\n.arm{fill:none;stroke:#117a37;stroke-width:2}\n"
      << "text.arm{fill:#117a37;stroke:none}\n.cap{font-size:16px}\n"
      << ".shell{fill:none;stroke:#888;stroke-width:6;stroke-linecap:round}\n"
      << ".link{fill:none;stroke:#8a5a2b;stroke-width:8;stroke-linecap:round;opacity:0.6}\n"
      << ".pulley{fill:#e6eef7;stroke:#33567a;stroke-width:2}\n"
      << ".bar{fill:#bbb;stroke:#444;stroke-width:2}\n.centre{fill:#33567a}\n"
      << ".rope{fill:none;stroke:#c0392b;stroke-width:3;stroke-linejoin:round}\n"
      << ".bowden{fill:none;stroke:#999;stroke-width:9;stroke-linecap:round;opacity:0.5}\n"
      << ".spring{fill:none;stroke:#6c3483;stroke-width:2;stroke-linejoin:round}\n"
      << ".point{fill:#000}\n"
      << ".ref{stroke:#1a4f9c;stroke-width:1.2;stroke-dasharray:6 4;fill:none}\n"
      << ".dim{stroke:#1a4f9c;stroke-width:1.2;fill:none}\n"
      << ".ang{stroke:#1a4f9c;stroke-width:1.5;fill:none}\n"
      << "</style>\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << num(width) << "\" height=\"" << num(height)
      << "\" fill=\"#fff\"/>\n";
  for (const Shape& s : d.shapes) {
    const std::string cls = inkName(s.ink);
    switch (s.kind) {
      case ShapeKind::Polyline: {
        svg << "<path class=\"" << cls << "\"" << idAttr(s) << " d=\"";
        for (std::size_t i = 0; i < s.points.size(); ++i) {
          const Px q = at(s.points[i]);
          svg << (i == 0 ? "M " : " L ") << num(q.x) << " " << num(q.y);
        }
        svg << "\"/>\n";
        break;
      }
      case ShapeKind::Circle: {
        const Px c = at(s.points[0]);
        const double r_px =
            std::max(s.ink == Ink::Point ? 2.5 : 0.5, s.radius_m * 1000.0 * kSvgPxPerMm);
        svg << "<circle class=\"" << cls << "\"" << idAttr(s) << " cx=\"" << num(c.x) << "\" cy=\""
            << num(c.y) << "\" r=\"" << num(r_px) << "\"/>\n";
        break;
      }
      case ShapeKind::Dimension: {
        const Px a = at(s.points[0]), b = at(s.points[1]);
        svg << "<path class=\"" << cls << "\"" << idAttr(s) << " d=\"M " << num(a.x) << " "
            << num(a.y) << " L " << num(b.x) << " " << num(b.y) << " " << arrowHead(b, a) << " "
            << arrowHead(a, b) << "\"/>\n";
        break;
      }
      case ShapeKind::Text: {
        Px q = at(s.points[0]);
        q.y += 18.0 * s.line_offset;  // px per text line at 15 px
        const char* anchor = s.anchor == TextAnchor::Start ? "start"
                             : s.anchor == TextAnchor::End ? "end"
                                                           : "middle";
        svg << "<text class=\"" << cls << "\" x=\"" << num(q.x) << "\" y=\"" << num(q.y)
            << "\" text-anchor=\"" << anchor << "\">" << escape(s.text) << "</text>\n";
        break;
      }
    }
  }
  double y = frame_h + 18.0;
  for (const auto& line : d.caption) {
    svg << "<text class=\"cap\" x=\"16\" y=\"" << num(y) << "\">" << escape(line) << "</text>\n";
    y += kCaptionLine;
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace exo::torque
