// The SVG writer of the mechanism drawing (mechanism_svg.hpp): it writes the drawing's shapes.

#include <gtest/gtest.h>

#include <stdexcept>

#include "exo/common/units.hpp"
#include "exo/torque/mechanism_drawing.hpp"
#include "exo/torque/mechanism_svg.hpp"
#include "exo/torque/pulley.hpp"
#include "exo/torque/spring_cam.hpp"

using namespace exo;
using namespace exo::torque;

namespace {
std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}
}  // namespace

TEST(MechanismSvg, DrawsPulleysBarRopeSpringAndLabels) {
  const PulleyMechanism m;
  const MechanismDrawing d = buildMechanismDrawing(m, m.defaults(), degToRad(90.0));
  const std::string svg = renderDrawingSvg(d);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"pulley\""), 3u);
  EXPECT_EQ(count(svg, "class=\"bar\""), 1u);
  for (const char* id : {"rope", "spring", "spring_extension", "force_arm", "rail"})
    EXPECT_EQ(count(svg, std::string("id=\"") + id + "\""), 1u) << id;
  for (const char* label :
       {"\u03b1 = 40\u00b0", "\u03b2 = 0\u00b0", "\u03b8 = 90\u00b0", ">r1<", "r2 = 40 mm", ">r3<",
        "A\u2032", "B\u2032", "L_exo", "phase II", "\u0394L = "})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  // Every shape is written: one element per shape (paths, circles, texts) plus the captions.
  const std::size_t elements =
      count(svg, "<path ") + count(svg, "<circle ") + count(svg, "<text ") - d.caption.size();
  EXPECT_EQ(elements, d.shapes.size());
}

TEST(MechanismSvg, SpringCamDrawing) {
  const SpringCam m(SpringCam::Variant::ExactTangent);
  const std::string svg = renderDrawingSvg(buildMechanismDrawing(m, m.defaults(), degToRad(90.0)));
  for (const char* id : {"cam", "cable_a", "cable_b", "spring", "force_arm", "hinge"})
    EXPECT_EQ(count(svg, std::string("id=\"") + id + "\""), 1u) << id;
  EXPECT_NE(svg.find("compression "), std::string::npos);
  EXPECT_NE(svg.find("r\u2081 = "), std::string::npos);
}

TEST(MechanismSvg, InvalidDrawingThrowsWithTheReason) {
  const PulleyMechanism m;
  ParamValues p = m.defaults();
  p[pulley_param::kR1] = 0.008;
  const MechanismDrawing d = buildMechanismDrawing(m, p, 1.0);
  try {
    renderDrawingSvg(d);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), d.invalid_reason);
  }
}
