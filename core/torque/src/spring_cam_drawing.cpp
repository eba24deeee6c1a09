// The drawing of the spring-cam with Bowden cable (seed 000) at one arm angle: the cam at the
// angle gamma that puts the hinge at theta (calcCamPose), both cables with the tangent points
// calcCamCableExact computes, the force arms r_1 and r_2 about the cam axis O_1, the spring and
// the shoulder hinge. Frame: the cam frame of spring_cam.cpp (origin O_1, x right, y up).
//
// What the paper leaves unsaid (docs/decisions.md D-MECHVIEW-2): the cam module's figure is not
// in the text. Cable A leaves its roller O_2 running straight down into the spring housing, a
// tube whose top wall holds the compression spring; the cable runs through the spring to a plate
// below it, which first crosses the free cavity l_0 and then compresses the spring (SPEC 4.1:
// F_1 = 0 until x_1 - x_10 > l_0). Cable B leaves roller O_3 straight down through the Bowden
// cable (drawn short, schematic) to the shoulder hinge of radius r_0, placed below O_3, on which
// it winds clockwise as the arm lowers (alpha = alpha_0 - |x_2 - x_20| / r_0). The compression,
// the cavity and every arm are to scale; the coil's rest length (at least 30 mm) and the Bowden
// cable's length are schematic.

#include <algorithm>
#include <cmath>

#include "drawing_builder.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/spring_cam.hpp"

namespace exo::torque::drawing {
namespace {

constexpr double kArmReach = 0.014;                // m, drawn arm link beyond the hinge's rim
constexpr double kHingeDrop = 0.036;               // m, roller centres to the top of the hinge
constexpr double kHingeRestWrap = degToRad(45.0);  // cable B on the hinge at theta = alpha_0
constexpr double kHousingHalf = 0.007;             // m, half width of the spring housing

double wrapTwoPi(double a) {
  while (a < 0.0) a += 2.0 * kPi;
  while (a >= 2.0 * kPi) a -= 2.0 * kPi;
  return a;
}
Vec2 mirror(Vec2 v) {
  return {-v.x, v.y};
}

// Where everything is at one arm angle (the cam frame, m and rad).
struct CamLayout {
  double r, dr, r3, h, w, l0, r0, alpha0;  // the parameters
  double theta, gamma;                     // arm angle, cam angle
  Vec2 o1, oc, a_fix, o2, o3, exit_a, exit_b;
  // Spring housing below O_2 (schematic rest length; cavity and compression to scale).
  double x_s, y_wall, y_rest, y_plate, y_spring, y_tube;
  // Hinge below O_3: cable B arrives on its right side running down.
  Vec2 hinge, hinge_in;
  double hinge_wrap;     // cable B on the hinge, clockwise from its right side
  Vec2 b_cam, b_roller;  // cable B's tangent points (cable A's mirrored)
};

CamLayout layoutCam(const ParamValues& p, const CamPose& pose, double theta, bool paper) {
  CamLayout L;
  L.r = p[kCamR], L.dr = p[kCamDr], L.r3 = p[kRollerR3], L.h = p[kRollerH], L.w = p[kRollerW];
  L.l0 = p[kCavityL0], L.r0 = p[kHingeR0], L.alpha0 = p[kAlpha0];
  const double r = L.r, dr = L.dr, r3 = L.r3, h = L.h, w = L.w, l0 = L.l0, r0 = L.r0;
  L.theta = theta;
  L.gamma = pose.gamma_rad;
  const double gamma = L.gamma;
  L.o1 = {0.0, 0.0};
  L.oc = polar(dr, gamma);           // the cam's geometric centre O
  L.a_fix = L.oc + polar(r, gamma);  // A: both cables are fixed here
  L.o2 = {w, -h};                    // rollers: cable A (spring), cable B (hinge)
  L.o3 = {-w, -h};
  L.exit_a = L.o2 + Vec2{-r3, 0.0};  // cable A runs down from O_2's inner side
  L.exit_b = L.o3 + Vec2{r3, 0.0};   // cable B runs down from O_3's inner side

  const CamPose lowest = calcCamPose(p, 0.0, paper);  // the arm down: the largest pull
  const double pull_max = std::max(pose.pull_m, lowest.valid() ? lowest.pull_m : 0.0);
  const double rest = std::max(0.030, 1.5 * std::max(0.0, pull_max - l0));
  L.x_s = L.exit_a.x;
  L.y_wall = -h - r3 - 0.008;
  L.y_rest = L.y_wall - rest;             // the spring's free end, relaxed
  const double y_plate0 = L.y_rest - l0;  // the plate at gamma = 0
  L.y_plate = y_plate0 + pose.pull_m;
  L.y_spring = L.y_rest + pose.compression_m;
  L.y_tube = y_plate0 - 0.004;

  L.hinge = {L.exit_b.x - r0, -h - kHingeDrop - r0};
  L.hinge_in = L.hinge + Vec2{r0, 0.0};
  // The anchor turns with the arm (schematic wrap).
  L.hinge_wrap = std::clamp(kHingeRestWrap + L.alpha0 - theta, degToRad(10.0), degToRad(340.0));
  L.b_cam = mirror(pose.cable_b.cam_touch);
  L.b_roller = mirror(pose.cable_b.roller_touch);
  return L;
}

// The spring housing below O_2; the hinge below O_3 with the arm and theta.
void drawHousingAndHinge(Builder& b, const CamLayout& L) {
  const double r3 = L.r3, r0 = L.r0, theta = L.theta, x_s = L.x_s, y_wall = L.y_wall,
               y_tube = L.y_tube;
  const Vec2 exit_b = L.exit_b, hinge = L.hinge, hinge_in = L.hinge_in;
  b.polyline({{x_s - kHousingHalf, y_tube},
              {x_s - kHousingHalf, y_wall},
              {x_s + kHousingHalf, y_wall},
              {x_s + kHousingHalf, y_tube}},
             Ink::Shell, "housing");
  b.text({x_s + kHousingHalf + 0.002, y_wall + 0.002}, "housing", TextAnchor::Start, Ink::Note);

  b.line(exit_b + Vec2{0.0, -r3 - 0.004}, hinge_in + Vec2{0.0, 0.006}, Ink::Bowden, "bowden");
  b.text(exit_b + Vec2{-0.003, -0.5 * kHingeDrop}, "Bowden", TextAnchor::End, Ink::Note);
  b.circle(hinge, r0, Ink::Pulley, "hinge");
  b.circle(hinge, 0.0012, Ink::Centre);
  const double arm_dir = theta - kPi / 2.0;
  b.line(hinge, hinge + polar(r0 + kArmReach, arm_dir), Ink::Link, "arm");
  b.text(hinge + polar(r0 + kArmReach + 0.004, arm_dir), "arm", TextAnchor::Middle, Ink::Note);
  b.line(hinge, hinge + polar(r0 + 0.010, -kPi / 2.0), Ink::Reference);
  b.angleMark(hinge, r0 + 0.005, -kPi / 2.0, arm_dir, "", 0.0, "theta");
  b.text(hinge + polar(r0 + 0.013, 0.5 * (arm_dir - kPi / 2.0)), "\u03b8 = " + degText(theta),
         TextAnchor::Middle, Ink::Label, true);
  b.text(hinge + Vec2{0.0, -r0 - 0.006}, "hinge", TextAnchor::Middle, Ink::Note);
}

// The cam: crank O_1 -> O, the disc, its axis; the rollers.
void drawCam(Builder& b, const CamLayout& L) {
  const double r = L.r, r3 = L.r3;
  const Vec2 o1 = L.o1, oc = L.oc, o2 = L.o2, o3 = L.o3;
  b.circle(oc, r, Ink::Bar, "cam");
  b.line(o1, oc, Ink::Shell, "crank");
  b.circle(o1, 0.0010, Ink::Centre, "cam_axis");
  b.circle(oc, 0.0007, Ink::Centre);
  b.text(o1 + Vec2{0.0, 0.003}, "O\u2081", TextAnchor::Middle, Ink::Note, true);
  b.text(oc + Vec2{0.0, 0.003}, "O", TextAnchor::Middle, Ink::Note, true);
  b.text(oc + Vec2{0.0, r + 0.003}, "cam", TextAnchor::Middle, Ink::Note);
  b.circle(o2, r3, Ink::Pulley, "roller_a");
  b.circle(o3, r3, Ink::Pulley, "roller_b");
  b.circle(o2, 0.0007, Ink::Centre);
  b.circle(o3, 0.0007, Ink::Centre);
}

// Both cables, the spring and the plate, the tangent points.
void drawCables(Builder& b, const CamLayout& L, const CamPose& pose) {
  const double r = L.r, r3 = L.r3, r0 = L.r0, gamma = L.gamma, x_s = L.x_s, y_wall = L.y_wall,
               y_rest = L.y_rest, y_plate = L.y_plate, y_spring = L.y_spring, y_tube = L.y_tube,
               hinge_wrap = L.hinge_wrap;
  const Vec2 oc = L.oc, a_fix = L.a_fix, o2 = L.o2, o3 = L.o3, exit_a = L.exit_a, exit_b = L.exit_b,
             hinge = L.hinge, hinge_in = L.hinge_in, b_cam = L.b_cam, b_roller = L.b_roller;
  // Cable A: from A clockwise round the cam to B, the free length to D, counter-clockwise
  // round O_2 and down through the spring to the plate.
  const CamCable& ca = pose.cable_a;
  std::vector<Vec2> cable_a{a_fix};
  appendArc(cable_a, oc, r, gamma, -ca.wrap_rad, ca.cam_touch);
  cable_a.push_back(ca.roller_touch);
  appendArc(cable_a, o2, r3, angleOf(ca.roller_touch - o2),
            wrapTwoPi(kPi - angleOf(ca.roller_touch - o2)), exit_a);
  cable_a.push_back({x_s, y_plate});
  b.polyline(cable_a, Ink::Rope, "cable_a");
  b.polyline(zigzag({x_s, y_wall}, {x_s, y_spring}, 0.008, 6), Ink::Spring, "spring");
  b.line({x_s - kHousingHalf + 0.001, y_plate}, {x_s + kHousingHalf - 0.001, y_plate}, Ink::Link,
         "plate");
  b.line({x_s - kHousingHalf, y_rest}, {x_s + kHousingHalf + 0.004, y_rest}, Ink::Reference,
         "spring_rest");
  const double x_dim = x_s + kHousingHalf + 0.003;
  b.dimension({x_dim, y_rest}, {x_dim, y_spring}, Ink::Dimension, "spring_extension");
  // Its label under the housing, where the drawing has room at any scale.
  b.text({x_s + kHousingHalf, y_tube - 0.005}, "compression " + mmText(pose.compression_m),
         TextAnchor::End);
  if (y_plate < y_spring - 1e-9) {  // the plate has not reached the spring: the free cavity
    b.dimension({x_dim, y_plate}, {x_dim, y_rest}, Ink::Dimension, "cavity");
    b.text({x_dim + 0.0015, 0.5 * (y_plate + y_rest) - 0.0045},
           "cavity " + mmText(y_rest - y_plate), TextAnchor::Start, Ink::Label, true);
  }

  // Cable B: cable A's state at pi - gamma mirrored about the vertical through O_1 (eq. A-5):
  // counter-clockwise round the cam from A, clockwise round O_3, down to the hinge.
  const CamCable& cb = pose.cable_b;
  std::vector<Vec2> cable_b{a_fix};
  appendArc(cable_b, oc, r, gamma, cb.wrap_rad, b_cam);
  cable_b.push_back(b_roller);
  appendArc(cable_b, o3, r3, angleOf(b_roller - o3),
            -wrapTwoPi(kPi - angleOf(cb.roller_touch - o2)), exit_b);
  cable_b.push_back(hinge_in);
  // On the hinge: clockwise from its right side, hinge_wrap round it (layoutCam).
  appendArc(cable_b, hinge, r0, 0.0, -hinge_wrap, hinge + polar(r0, -hinge_wrap));
  b.polyline(cable_b, Ink::Rope, "cable_b");

  for (Vec2 q : {a_fix, ca.cam_touch, ca.roller_touch, b_cam, b_roller})
    b.circle(q, 0.00045, Ink::Point);
  b.circle(hinge + polar(r0, -hinge_wrap), 0.0006, Ink::Point, "hinge_anchor");
  b.text(a_fix + polar(0.003, gamma), "A", TextAnchor::Middle, Ink::Note, true);
  b.text(o2 + Vec2{r3 + 0.002, 0.0}, "cable A", TextAnchor::Start, Ink::Note);
  b.text(o3 + Vec2{-r3 - 0.002, 0.0}, "cable B", TextAnchor::End, Ink::Note);
}

void drawForceArms(Builder& b, const CamLayout& L, const CamPose& pose) {
  const double h = L.h, w = L.w, r0 = L.r0;
  const Vec2 o1 = L.o1, hinge = L.hinge, hinge_in = L.hinge_in, b_cam = L.b_cam,
             b_roller = L.b_roller;
  const CamCable& ca = pose.cable_a;
  // Force arms: r_1 and r_2 about O_1 (perpendiculars to the free lengths), r_0 at the hinge.
  const Vec2 foot_a = footOnLine(o1, ca.cam_touch, ca.roller_touch - ca.cam_touch);
  const Vec2 foot_b = footOnLine(o1, b_cam, b_roller - b_cam);
  b.dimension(o1, foot_a, Ink::ForceArm, "force_arm");
  // The arms' labels stacked below the rollers' line, between the Bowden cable and the housing.
  b.text({0.15 * w, -h - 0.008}, "r\u2081 = " + mmText(pose.arm_a_m), TextAnchor::Middle,
         Ink::ForceArm);
  b.dimension(o1, foot_b, Ink::ForceArm, "force_arm_b");
  b.text({0.15 * w, -h - 0.008}, "r\u2082 = " + mmText(pose.arm_b_m), TextAnchor::Middle,
         Ink::ForceArm)
      .line_offset = 1;
  b.dimension(hinge, hinge_in, Ink::ForceArm, "hinge_arm");
  b.text(hinge + Vec2{0.5 * r0, 0.003}, "r\u2080 = " + mmText(r0), TextAnchor::Middle,
         Ink::ForceArm, true);
}

// The drawing's figures, state, frame and caption.
void finishCamDrawing(MechanismDrawing& d, const CamLayout& L, const CamPose& pose) {
  const double r = L.r, dr = L.dr, r3 = L.r3, h = L.h, w = L.w, l0 = L.l0, r0 = L.r0,
               alpha0 = L.alpha0, gamma = L.gamma, theta = L.theta, x_s = L.x_s, y_tube = L.y_tube;
  const Vec2 hinge = L.hinge;
  d.extension_m = pose.compression_m;
  d.force_arm_m = pose.arm_a_m;
  d.force_arm_name = "r_1";
  d.state = pose.at_rest                ? "cam at rest, cable B slack"
            : pose.compression_m <= 0.0 ? "spring not yet compressed (free cavity l_0)"
                                        : "spring compressed";
  const double sweep = dr + r + 0.004;  // the disc's reach at any cam angle
  fitFrame(d,
           {{-sweep, -sweep},
            {sweep, sweep},
            {x_s, y_tube},
            hinge - Vec2{r0 + kArmReach + 0.004, r0 + kArmReach + 0.004},
            hinge + Vec2{r0 + kArmReach + 0.004, r0 + kArmReach + 0.004}},
           0.004);
  d.caption = {d.title + " at \u03b8 = " + degText(theta),
               "\u03c4 = " + formatFixed(d.torque_Nm, 2) + " N\u00b7m, spring compression " +
                   mmText(pose.compression_m) + ", r\u2081 = " + mmText(pose.arm_a_m) +
                   ", r\u2082 = " + mmText(pose.arm_b_m) +
                   ", cam angle \u03b3 = " + degText(gamma) + ", " + d.state,
               "r = " + mmText(r) + ", \u0394r = " + mmText(dr) + ", r\u2083 = " + mmText(r3) +
                   ", h = " + mmText(h) + ", w = " + mmText(w) + ", l\u2080 = " + mmText(l0) +
                   ", r\u2080 = " + mmText(r0) + ", \u03b1\u2080 = " + degText(alpha0)};
}

}  // namespace

void buildSpringCamDrawing(MechanismDrawing& d, const ParamValues& p, bool paper) {
  const double theta = d.theta_rad;
  const CamPose pose = calcCamPose(p, theta, paper);
  if (!pose.valid()) {
    d.invalid_reason = pose.invalid_reason;
    return;
  }
  const CamLayout L = layoutCam(p, pose, theta, paper);
  Builder b(d);
  drawHousingAndHinge(b, L);
  drawCam(b, L);
  drawCables(b, L, pose);
  drawForceArms(b, L, pose);
  finishCamDrawing(d, L, pose);
}

}  // namespace exo::torque::drawing
