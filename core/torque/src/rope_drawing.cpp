// The drawing of the rope generators (HIT-POSE pulley/wire, seed 001; HIT-SASE motorised,
// seed 002) at one arm angle: every circle, tangent point and wrap arc comes from
// calcRopeState, the torque and the spring extension from the mechanism's curve.
//
// What the papers leave unsaid (docs/decisions.md D-MECHVIEW-1): where the spring group sits.
// It is drawn below pulley 4, hanging from the rope that leaves pulley 4 downwards, its far end
// fixed; the extension dL is drawn to scale (the coil's rest length, 20 mm, is schematic). The
// fixed end is placed for the largest extension over 0-180 deg, so the rope between pulley 4
// and the spring shortens by exactly the extension gained.

#include <algorithm>
#include <cmath>

#include "drawing_builder.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley.hpp"

namespace exo::torque::drawing {
namespace {

constexpr double kSpringRest = 0.020;   // m, drawn rest length of the spring group (schematic)
constexpr double kSpringGap = 0.006;    // m, rope from pulley 4 to the spring at full extension
constexpr double kSpringWidth = 0.005;  // m
constexpr double kArmLength = 0.034;    // m, drawn arm link

double wrapTwoPi(double a) {
  while (a < 0.0) a += 2.0 * kPi;
  while (a >= 2.0 * kPi) a -= 2.0 * kPi;
  return a;
}

// The guide rail, the arm, r1, the angles theta and beta, and r2.
void drawRopeFrame(Builder& b, const PulleyGeometry& g, const RopeState& st, double theta) {
  const Vec2 o{0.0, 0.0};
  const double R = g.radius;
  const double psi2 = calcPulley2Angle(g, theta);
  const double arm_dir = theta - kPi / 2.0;

  // Shell: the guide rail; the arm link and pulley 2's mounting radius r1.
  const double rail_top = std::max(st.pulley3.y, st.pulley4.y) + R + 0.006;
  const double rail_bottom = std::min(st.pulley3.y, st.pulley4.y) - R - 0.006;
  b.line({-g.r2, rail_bottom}, {-g.r2, rail_top}, Ink::Shell, "rail");
  b.text({-g.r2 - 0.004, rail_top + 0.002}, "guide rail", TextAnchor::End, Ink::Note, true);
  b.line(o, polar(kArmLength, arm_dir), Ink::Link, "arm");
  b.text(polar(kArmLength + 0.003, arm_dir), "arm", TextAnchor::Middle, Ink::Note);
  b.line(o, st.pulley2, Ink::Dimension, "r1");
  b.text(polar(0.5 * g.r1, psi2) + polar(0.003, psi2 + kPi / 2.0), "r1", TextAnchor::Middle,
         Ink::Label, true);

  // theta from the hanging direction to the arm; beta from the horizontal to pulley 3.
  b.line(o, polar(0.030, -kPi / 2.0), Ink::Reference);
  b.angleMark(o, 0.009, -kPi / 2.0, arm_dir, "", 0.0, "theta");
  b.text(polar(0.016, 0.5 * (arm_dir - kPi / 2.0)), "\u03b8 = " + degText(theta),
         TextAnchor::Middle, Ink::Label, true);
  b.line(o, {-g.r2, 0.0}, Ink::Reference);
  b.line(o, st.pulley3, Ink::Reference);
  {
    const double a3 = wrapTwoPi(angleOf(st.pulley3));
    b.angleMark(o, 0.020, std::min(kPi, a3), std::max(kPi, a3), "", 0.0, "beta");
    b.text(polar(0.020, 0.5 * (kPi + a3)) + Vec2{0.0, 0.003}, "\u03b2 = " + degText(g.beta),
           TextAnchor::Middle, Ink::Label, true);
  }
  // r2: a dimension from O's vertical to the rail, above the rail.
  const double ydim = std::max(rail_top, g.r1 + R) + 0.014;
  b.line(o, {0.0, ydim}, Ink::Reference);
  b.dimension({0.0, ydim}, {-g.r2, ydim}, Ink::Dimension, "r2");
  b.text({-0.5 * g.r2, ydim + 0.002}, "r2 = " + mmText(g.r2), TextAnchor::Middle, Ink::Label, true);
}

// The joint bar, pulleys 2, 3 and 4, and the angle alpha.
void drawRopePulleys(Builder& b, const PulleyGeometry& g, const RopeState& st, double theta) {
  const Vec2 o{0.0, 0.0};
  const double R = g.radius;
  const double psi2 = calcPulley2Angle(g, theta);
  // Circles: the joint bar and pulleys 2, 3, 4 with their centres.
  b.circle(o, g.r3, Ink::Bar, "bar");
  b.text({0.0035, -0.0075}, "r3", TextAnchor::Start, Ink::Label, true);
  const std::pair<Vec2, const char*> pulleys[] = {
      {st.pulley2, "2"}, {st.pulley3, "3"}, {st.pulley4, "4"}};
  for (const auto& [c, name] : pulleys) {
    b.circle(c, R, Ink::Pulley, std::string("pulley") + name);
    b.circle(c, 0.0008, Ink::Centre);
    b.text(c + Vec2{0.0, -0.0045}, name, TextAnchor::Middle, Ink::Note, true);
  }
  b.text(st.pulley2 + polar(R + 0.0045, psi2), "pulley 2", TextAnchor::Middle, Ink::Note);
  // alpha: from the hole pattern's zero line back to pulley 2.
  b.line(o, polar(0.040, psi2 + g.alpha), Ink::Reference);
  b.angleMark(o, 0.013, psi2, psi2 + g.alpha, "", 0.0, "alpha");
  b.text(polar(0.034, psi2 + 0.5 * g.alpha), "\u03b1 = " + degText(g.alpha), TextAnchor::Middle,
         Ink::Label, true);
}

void drawRopePath(Builder& b, const PulleyGeometry& g, const RopeState& st) {
  const Vec2 o{0.0, 0.0};
  const double R = g.radius;
  // The rope from A' to B': clockwise on pulley 2, counter-clockwise on the bar (phase I) and
  // on pulley 3; every tangent point a vertex as calcRopeState gives it.
  std::vector<Vec2> rope{st.anchor};
  appendArc(rope, st.pulley2, R, angleOf(st.anchor - st.pulley2), -st.wrap2_rad, st.leave2);
  if (st.on_bar) {
    rope.push_back(st.bar_in);
    appendArc(rope, o, g.r3, angleOf(st.bar_in), st.wrap_bar_rad, st.bar_out);
  }
  rope.push_back(st.enter3);
  appendArc(rope, st.pulley3, R, angleOf(st.enter3 - st.pulley3), st.wrap3_rad, st.leave3);
  rope.push_back(st.enter4);
  b.polyline(rope, Ink::Rope, "rope");
}

// The rope beyond B' and the spring group at extension `ext` (fixed end placed for ext_max).
void drawSpringGroup(Builder& b, const PulleyGeometry& g, const RopeState& st, double ext,
                     double ext_max) {
  const double R = g.radius;
  // Beyond B': round pulley 4 until the rope runs down (HIT-POSE: it arrives running down on
  // pulley 4's left side; HIT-SASE: clockwise to its right side), then down to the spring.
  const bool guide = g.exit == RopeExit::GuidePulley;
  const Vec2 exit = st.pulley4 + Vec2{guide ? -R : R, 0.0};
  std::vector<Vec2> tail{st.enter4};
  if (!guide) {
    const double a4 = angleOf(st.enter4 - st.pulley4);
    appendArc(tail, st.pulley4, R, a4, -wrapTwoPi(a4), exit);
  }
  const double y_fixed = exit.y - kSpringGap - ext_max - kSpringRest;  // the spring's fixed end
  const double y_rest = y_fixed + kSpringRest;
  const Vec2 spring_top{exit.x, y_rest + ext};
  tail.push_back(spring_top);
  b.polyline(tail, Ink::Rope, "rope_to_spring");
  b.polyline(zigzag(spring_top, {exit.x, y_fixed}, kSpringWidth, 7), Ink::Spring, "spring");
  b.line({exit.x - 0.005, y_fixed}, {exit.x + 0.005, y_fixed}, Ink::Shell, "spring_anchor");
  for (int i = 0; i < 4; ++i) {
    const double x = exit.x - 0.0045 + 0.003 * i;
    b.line({x, y_fixed}, {x - 0.002, y_fixed - 0.002}, Ink::Shell);
  }
  const double x_dim = exit.x + 0.0065;
  b.line({exit.x - 0.004, y_rest}, {x_dim + 0.001, y_rest}, Ink::Reference, "spring_rest");
  b.dimension({x_dim, y_rest}, spring_top + Vec2{x_dim - exit.x, 0.0}, Ink::Dimension,
              "spring_extension");
  b.text({x_dim + 0.0015, y_rest + 0.5 * ext - 0.0015},
         ext > 0.0 ? "\u0394L = " + mmText(ext) : std::string("\u0394L = 0 (rope slack)"),
         TextAnchor::Start);
  b.text({exit.x, y_fixed - 0.0055}, "spring group", TextAnchor::Middle, Ink::Note);
}

// The tangent points, the labels A' and B', and the force arm L_exo.
void drawRopePoints(Builder& b, const PulleyGeometry& g, const RopeState& st) {
  const Vec2 o{0.0, 0.0};
  const double R = g.radius;
  for (Vec2 q : {st.anchor, st.leave2, st.enter3, st.leave3, st.enter4})
    b.circle(q, 0.00045, Ink::Point);
  if (st.on_bar)
    for (Vec2 q : {st.bar_in, st.bar_out}) b.circle(q, 0.00045, Ink::Point);
  b.text(st.anchor + polar(0.003, angleOf(st.anchor - st.pulley2)), "A\u2032", TextAnchor::Middle,
         Ink::Note, true);
  b.text(st.pulley4 + polar(R + 0.0035, angleOf(st.enter4 - st.pulley4)), "B\u2032",
         TextAnchor::Middle, Ink::Note, true);

  // L_exo: the perpendicular from O to the rope leaving pulley 2 (seed 001 eq. 1).
  const Vec2 to = st.on_bar ? st.bar_in : st.enter3;
  const Vec2 foot = footOnLine(o, st.leave2, to - st.leave2);
  b.dimension(o, foot, Ink::ForceArm, "force_arm");
  b.text({-0.004, -0.0085}, "L_exo = " + mmText(st.moment_arm_m), TextAnchor::End, Ink::ForceArm);
}

// The drawing's figures, state, frame and caption.
void finishRopeDrawing(MechanismDrawing& d, const ParamValues& p, bool motorised,
                       const PulleyGeometry& g, const RopeState& st, double ext) {
  const double theta = d.theta_rad;
  const double R = g.radius;
  d.force_arm_m = st.moment_arm_m;
  d.force_arm_name = "L_exo";
  d.phase = st.on_bar ? 1 : 2;
  d.state = st.on_bar ? "phase I (rope on the joint bar)" : "phase II (rope off the bar)";
  if (motorised && p[motorised_param::kLevel] == 0.0)
    d.state += ", free mode (wire slack)";
  else if (ext <= 0.0)
    d.state += ", rope slack";

  // The frame: the arm link's sweep, the rail and the spring at every angle.
  fitFrame(d, {{-kArmLength - 0.004, -kArmLength - 0.004}, {kArmLength + 0.004, kArmLength}},
           0.004);
  d.caption = {d.title + " at \u03b8 = " + degText(theta),
               "\u03c4 = " + formatFixed(d.torque_Nm, 2) +
                   " N\u00b7m, spring extension \u0394L = " + mmText(ext) +
                   ", L_exo = " + mmText(st.moment_arm_m) + ", " + d.state,
               "r1 = " + mmText(g.r1) + ", r2 = " + mmText(g.r2) + ", r3 = " + mmText(g.r3) +
                   ", pulley radius " + mmText(R) + ", \u03b1 = " + degText(g.alpha) +
                   ", \u03b2 = " + degText(g.beta) + ", L_A\u2032B\u2032 = " + mmText(st.length_m)};
}

}  // namespace

void buildRopeDrawing(MechanismDrawing& d, const ParamValues& p, double ext, double ext_max,
                      bool motorised) {
  const PulleyGeometry g = motorised ? motorisedGeometryOf(p) : pulleyGeometryOf(p);
  const double theta = d.theta_rad;
  const RopeState st = calcRopeState(g, theta);
  if (!st.valid()) {
    d.invalid_reason = "no rope path at theta = " + degText(theta) + ": " + st.invalid_reason;
    return;
  }
  Builder b(d);
  drawRopeFrame(b, g, st, theta);
  drawRopePulleys(b, g, st, theta);
  drawRopePath(b, g, st);
  drawSpringGroup(b, g, st, ext, ext_max);
  d.extension_m = ext;
  drawRopePoints(b, g, st);
  finishRopeDrawing(d, p, motorised, g, st, ext);
}

}  // namespace exo::torque::drawing
