// The mechanism drawing (mechanism_svg.hpp): it shows what the geometry computes.

#include <gtest/gtest.h>

#include <stdexcept>

#include "exo/common/units.hpp"
#include "exo/torque/mechanism_svg.hpp"
#include "exo/torque/pulley.hpp"

using namespace exo;
using namespace exo::torque;

namespace {
std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}
}  // namespace

TEST(MechanismSvg, DrawsPulleysBarRopeAndLabels) {
  const PulleyGeometry g = pulleyGeometryOf(PulleyMechanism().defaults());
  const std::string svg = renderPulleySvg(g, degToRad(90.0), {});
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"pulley\""), 3u);
  EXPECT_EQ(count(svg, "class=\"bar\""), 1u);
  EXPECT_EQ(count(svg, "class=\"rope\""), 1u);
  for (const char* label : {"\u03b1 = 40\u00b0", "\u03b2 = 0\u00b0", "\u03b8 = 90\u00b0", ">r1<",
                            "r2 = 40 mm", ">r3<", "A\u2032", "B\u2032", "L_exo", "phase II"})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
}

TEST(MechanismSvg, PhaseOneDrawingWrapsTheBar) {
  const PulleyGeometry g = pulleyGeometryOf(PulleyMechanism().defaults());
  const std::string svg = renderPulleySvg(g, degToRad(20.0), {});
  EXPECT_NE(svg.find("phase I (rope on the joint bar)"), std::string::npos);
  // Rope path: arc on pulley 2, arc on the bar, arc on pulley 3 = three "A" commands.
  const std::size_t start = svg.find("class=\"rope\" d=\"");
  const std::string d = svg.substr(start, svg.find("\"/>", start) - start);
  EXPECT_EQ(count(d, " A "), 3u) << d;
  const std::string svg2 = renderPulleySvg(g, degToRad(120.0), {});
  const std::size_t s2 = svg2.find("class=\"rope\" d=\"");
  EXPECT_EQ(count(svg2.substr(s2, svg2.find("\"/>", s2) - s2), " A "), 2u);
}

TEST(MechanismSvg, ImpossibleGeometryThrowsWithTheReason) {
  PulleyGeometry g = pulleyGeometryOf(PulleyMechanism().defaults());
  g.r1 = 0.008;
  EXPECT_THROW(renderPulleySvg(g, 1.0, {}), std::invalid_argument);
}
