// Rope path of the pulley/wire torque generator (HIT-POSE, seed 001; SPEC 4.2).
//
// The paper's drawings of the rope path (its Fig. 6-7) are not in the text, so the geometry is
// built here from what the text states, and then checked against every fact it states
// (tests/torque/test_pulley*.cpp). docs/img/pulley_90deg.svg is this geometry drawn by the
// code itself (exostudio-cli mechanism-svg).
//
// Circles (torso frame: O = sagittal F/E joint, x forward, y up):
//   * the F/E joint bar, radius r3, centred on O, fixed to the shell;
//   * pulley 2, radius R, fixed to the arm link at distance r1 from O. Its centre is at polar
//     angle psi2 = theta - alpha + 3 deg: the arm link points at theta - 90 deg, and the hole
//     pattern's zero line is 93 deg ahead of it, alpha being measured back from that line
//     (D-TORQUE-B-1). A larger alpha moves pulley 2 back, so the arm must rise further before
//     the rope reaches its best lever: PATA rises one degree per degree of alpha (eq. 4);
//   * pulley 3, radius R, on a vertical guide rail behind O at x = -r2, its centre at rail
//     coordinate y = r2 tan(beta): seen from O it sits at polar angle pi - beta, so raising beta
//     brings it one degree closer to the arm and the PATA falls one degree per degree (k = 1 in
//     eq. 4, D-TORQUE-B-2);
//   * pulley 4, where L_A'B' ends (B'): on the rail 20 mm below pulley 3, riding with it
//     (HIT-POSE), or fixed where pulley 3 starts at beta = -30 deg (HIT-SASE, seed 002).
//
// The rope, followed from A' to B', with its winding sense on each circle:
//   A' is a point on the rim of pulley 2, 60 deg clockwise from the outward radius. The rope
//   wraps pulley 2 clockwise and leaves it on the side facing O (D-TORQUE-B-3), then either
//   (phase I) crosses to the top of the bar, wraps it counter-clockwise and runs to pulley 3, or
//   (phase II) runs straight to pulley 3; it passes over the top of pulley 3 (counter-clockwise)
//   and runs down the rail to pulley 4.
//
// Every straight piece is a common tangent of two circles. With signed radii s (positive when
// the rope turns counter-clockwise round the circle, i.e. the centre lies on its left), the
// tangent from circle (c1, s1) to circle (c2, s2) has unit normal n with n . (c2 - c1) = s1 - s2,
// touches them at c1 + s1 n and c2 + s2 n, and runs along w = n turned +90 deg. With
// D = |c2 - c1| and u its direction: n = (s1 - s2)/D u + sqrt(1 - ((s1 - s2)/D)^2) right(u).
// No inverse trigonometry is needed for the tangents; the square root is negative exactly when
// the circles overlap so much that no such tangent exists (an invalid set, never a NaN).
//
// Phase I or II: the taut rope lies on the bar exactly when the bar path would wrap the bar by a
// positive angle; when the straight line from pulley 2 to pulley 3 clears the bar, the same
// construction gives a negative wrap. At the critical angle theta_c the wrap is zero and both
// paths coincide, so length and moment arm are continuous there.
//
// Length and moment arm. L_A'B' = R wrap2 + |first tangent| (+ r3 wrap_bar + |bar tangent|)
// + R wrap3 + |pulley 3 -> pulley 4|. The tension F_s acts on the arm along the rope leaving
// pulley 2 (direction w from the tangent point p), so the assist torque is F_s L_exo with
// L_exo = p x w (z component), the signed perpendicular distance from O to that line (seed 001
// eq. 1). In phase I that line is tangent to the bar, so L_exo = r3 exactly. Because everything
// the rope touches on the arm turns with the arm and everything else is fixed, virtual work
// gives dL_A'B'/dtheta = -L_exo exactly: the spring energy 1/2 K dL^2 and the torque
// K dL L_exo are consistent by construction (checked with finite differences in the tests).

#include "exo/torque/pulley_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

#include "exo/common/format.hpp"
#include "exo/common/units.hpp"

namespace exo::torque {
namespace {

Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
Vec2 operator*(double s, Vec2 a) {
  return {s * a.x, s * a.y};
}
double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
double norm(Vec2 a) {
  return std::sqrt(a.x * a.x + a.y * a.y);
}
Vec2 left(Vec2 a) {
  return {-a.y, a.x};
}
Vec2 right(Vec2 a) {
  return {a.y, -a.x};
}

constexpr double kTwoPi = 2.0 * kPi;
/// Zero line of pulley 2's hole pattern relative to the arm's normal (D-TORQUE-B-1).
constexpr double kMountZero = degToRad(3.0);
/// A' sits this far clockwise from pulley 2's outward radius (docs/decisions.md D-TORQUE-B-3).
constexpr double kAnchorOffset = degToRad(-60.0);
/// Largest wrap on pulley 2 before the rope would have unwound past A' (rad).
constexpr double kMaxWrap2 = degToRad(330.0);
/// Geometric slack for touching circles (m): 1 micrometre, far below any tolerance of the parts.
constexpr double kEps = 1e-9;

struct Tangent {
  Vec2 p1, p2;  ///< touching points on circle 1 and 2
  Vec2 w;       ///< unit direction from p1 to p2
  double length = 0.0;
  bool ok = false;
};

/// Common tangent leaving circle (c1, s1) and reaching circle (c2, s2); signed radii as in the
/// file comment. ok = false when the circles overlap too much for it to exist.
Tangent calcTangent(Vec2 c1, double s1, Vec2 c2, double s2) {
  Tangent t;
  const Vec2 d = c2 - c1;
  const double d2 = dot(d, d);
  const double c = s1 - s2;
  const double t2 = d2 - c * c;  // squared tangent length
  if (d2 <= kEps * kEps || t2 < -kEps * kEps) return t;
  // The two square roots are independent (they overlap in the pipeline); one division.
  const double dist = std::sqrt(d2);
  const double len = std::sqrt(std::max(0.0, t2));
  const double inv = 1.0 / dist;
  const Vec2 u = inv * d;
  const double q = c * inv;    // cos of the angle between u and n
  const double h = len * inv;  // its sine
  const Vec2 n = q * u + h * right(u);
  t.p1 = c1 + s1 * n;
  t.p2 = c2 + s2 * n;
  t.w = left(n);
  t.length = len;
  t.ok = true;
  return t;
}

/// True when the segment [a, b] passes strictly inside the circle (c, radius).
bool segmentCrossesCircle(Vec2 a, Vec2 b, Vec2 c, double radius) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  double s = len2 > 0.0 ? dot(c - a, ab) / len2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  const Vec2 foot = a + s * ab;
  const Vec2 off = c - foot;
  const double r = radius - 1e-7;  // 0.1 um: touching is not crossing
  return dot(off, off) < r * r;
}

/// x wrapped into [0, 2 pi).
/// (The arguments are sums of a few angles, so a few turns at most: loops beat floor(), which is a
/// library call on baseline x86-64.)
double wrapTwoPi(double x) {
  while (x < 0.0) x += kTwoPi;
  while (x >= kTwoPi) x -= kTwoPi;
  return x;
}
/// x wrapped into (-pi, pi].
double wrapPi(double x) {
  while (x <= -kPi) x += kTwoPi;
  while (x > kPi) x -= kTwoPi;
  return x;
}

/// Like segmentCrossesCircle, with a cheap early out: when the segment's line (through a,
/// unit direction w) keeps `radius` from c, the segment cannot cross.
bool segmentCrossesCircleFast(Vec2 a, Vec2 b, Vec2 w, Vec2 c, double radius) {
  if (std::abs(cross(c - a, w)) >= radius) return false;
  return segmentCrossesCircle(a, b, c, radius);
}
double dirAngle(Vec2 w) {
  return std::atan2(w.y, w.x);
}

std::string mm(double m) {
  return formatNumber(m * 1000.0, 4) + " mm";
}

}  // namespace

double calcPulley2Angle(const PulleyGeometry& g, double theta_rad) {
  return theta_rad - g.alpha + kMountZero;  // docs/decisions.md D-TORQUE-B-1
}

std::string findPulleyLayoutProblem(const PulleyGeometry& g) {
  if (g.r1 <= g.radius + g.r3)
    return "pulley 2 (radius " + mm(g.radius) + ") at r1 = " + mm(g.r1) +
           " overlaps the joint bar (radius r3 = " + mm(g.r3) + "): r1 must exceed " +
           mm(g.radius + g.r3);
  if (g.r2 <= g.radius + g.r3)
    return "the guide rail at r2 = " + mm(g.r2) +
           " puts pulley 3 on the joint bar: r2 must exceed " + mm(g.radius + g.r3);
  if (g.r2 - g.radius <= g.r1 + g.radius)
    return "pulley 2's circle (r1 + R = " + mm(g.r1 + g.radius) +
           ") reaches the guide rail's pulleys (r2 - R = " + mm(g.r2 - g.radius) +
           "): r2 must exceed r1 + 2 R";
  return {};
}

double calcRailPosition(double r2_m, double beta_rad) {
  return r2_m * std::tan(beta_rad);
}

RopeSolver::RopeSolver(const PulleyGeometry& g) : g_(g) {
  const double R = g.radius;
  pulley3_ = {-g.r2, calcRailPosition(g.r2, g.beta)};  // docs/decisions.md D-TORQUE-B-2
  if (g.exit == RopeExit::GuidePulley) {
    pulley4_ = pulley3_ - Vec2{0.0, kGuideSpacing};
    leave3_fixed_ = pulley3_ - Vec2{R, 0.0};
    enter4_ = pulley4_ - Vec2{R, 0.0};
    exit_length_ = kGuideSpacing;
    exit_ok_ = true;
  } else {
    // Fixed where pulley 3 starts (beta = -30 deg), touching it there: d_c = d + 2R (seed 002).
    pulley4_ = {-g.r2, -g.r2 * std::tan(degToRad(30.0)) - 2.0 * R};
    const Tangent t34 = calcTangent(pulley3_, R, pulley4_, -R);
    exit_ok_ = t34.ok;
    leave3_fixed_ = t34.p1;
    enter4_ = t34.p2;
    exit_length_ = t34.length;  // = sqrt(d_c^2 - (R2 + R3)^2) = l_p
  }
  const Vec2 origin{0.0, 0.0};
  const Tangent fb = calcTangent(origin, g.r3, pulley3_, R);
  from_bar_ok_ = fb.ok;
  from_bar_p1_ = fb.p1;
  from_bar_p2_ = fb.p2;
  from_bar_length_ = fb.length;
  // Pulley 2 -> bar is rigid in pulley 2's frame (the bar is centred on O): solve it once with
  // pulley 2 on the x axis and turn it with the arm.
  const Tangent tb = calcTangent(Vec2{g.r1, 0.0}, -R, origin, g.r3);
  to_bar_ok_ = tb.ok;
  bar_local_p1_ = tb.p1;
  bar_local_p2_ = tb.p2;
  bar_local_w_ = tb.w;
  to_bar_length_ = tb.length;
  bar_local_dir_ = dirAngle(tb.w);
  from_bar_dir_ = dirAngle(fb.w);
  leave3_angle_ = dirAngle(leave3_fixed_ - pulley3_);
  {
    const Vec2 e = enter4_ - leave3_fixed_;
    const double el = norm(e);
    exit_dir_ = el > 0.0 ? (1.0 / el) * e : Vec2{0.0, -1.0};
  }
  from_bar_hits_pulley4_ = fb.ok && segmentCrossesCircle(fb.p1, fb.p2, pulley4_, R);
  anchor_c_ = std::cos(kAnchorOffset);
  anchor_s_ = std::sin(kAnchorOffset);
}

namespace {

/// Direction angle of the unit vector w. With the previous sample's direction in `dir`: that
/// angle plus the turn between the two, asin(w_prev x w) by its odd series to x^7 (for
/// |x| <= 0.01 the first term left out, 35 x^9 / 1152, is below 1e-19 rad; a 0.1 deg grid turns
/// the rope by about 2e-3 rad a sample). The sum drifts by at most half an ulp of 2 pi a sample;
/// calcRopeCurve starts again from atan2 every 64 samples (D-BENCH-2). Otherwise atan2.
double directionAngle(Vec2 w, RopeDirection* dir) {
  double angle = 0.0;
  bool stepped = false;
  if (dir != nullptr && dir->have) {
    const double x = dir->wx * w.y - dir->wy * w.x;
    if (std::abs(x) <= 0.01 && dir->wx * w.x + dir->wy * w.y > 0.0) {
      const double x2 = x * x;
      angle = dir->angle_rad + x * (1.0 + x2 * (1.0 / 6 + x2 * (3.0 / 40 + x2 * (5.0 / 112))));
      stepped = true;
    }
  }
  if (!stepped) angle = dirAngle(w);
  if (dir != nullptr) *dir = {w.x, w.y, angle, true};
  return angle;
}

}  // namespace

// The construction, once for both outputs: RopeState (every point, for drawing and tests) and
// RopeSpan (length and moment arm, for curves), which skips the points. Returns the reason the
// path does not exist, or null.
template <class Out, class Line>
const char* RopeSolver::solve(double theta_rad, double c, double s, RopeDirection* dir,
                              const Line* direct_given, Out& out) const {
  // Wrap angles come from the directions of the straight pieces, not from atan2 of points: on a
  // circle wound counter-clockwise the touching point sits at (direction - 90 deg), on one wound
  // clockwise at (direction + 90 deg), so each wrap is a difference of direction angles. Phase I
  // needs no inverse trigonometry at all (its directions turn rigidly with the arm); phase II one
  // atan2, or none when `dir` carries the previous sample's direction. This keeps a 1801-sample
  // curve well under 60 us (bench/bench_pulley.cpp).
  constexpr bool kFull = std::is_same_v<Out, RopeState>;
  const PulleyGeometry& g = g_;
  const double R = g.radius;
  const double psi2 = calcPulley2Angle(g, theta_rad);
  const auto turn = [c, s](Vec2 v) { return Vec2{c * v.x - s * v.y, s * v.x + c * v.y}; };
  const Vec2 pulley2 = g.r1 * Vec2{c, s};
  if constexpr (kFull) {
    out.pulley2 = pulley2;
    out.pulley3 = pulley3_;
    out.pulley4 = pulley4_;
    out.anchor = pulley2 + R * Vec2{c * anchor_c_ - s * anchor_s_, s * anchor_c_ + c * anchor_s_};
  }
  if (!to_bar_ok_ || !from_bar_ok_) return "pulley 2 or 3 overlaps the joint bar";
  if (!exit_ok_) return "pulleys 3 and 4 overlap";

  // Signed radii: pulley 2 clockwise (-R), bar and pulley 3 counter-clockwise (+).
  const double dir_to_bar = psi2 + bar_local_dir_;
  const double bar_wrap = wrapPi(from_bar_dir_ - dir_to_bar);
  double dir_leave2 = 0.0;  // direction of the rope leaving pulley 2
  double dir_enter3 = 0.0;  // direction of the rope reaching pulley 3
  double length = 0.0;
  if (bar_wrap > 0.0) {  // phase I: the rope lies on the bar
    out.on_bar = true;
    const Vec2 w = turn(bar_local_w_);
    const Vec2 leave2 = turn(bar_local_p1_);
    out.moment_arm_m = cross(leave2, w);  // = r3: tangent to the bar
    if constexpr (kFull) {
      out.leave2 = leave2;
      out.bar_in = turn(bar_local_p2_);
      out.bar_out = from_bar_p1_;
      out.wrap_bar_rad = bar_wrap;
      out.enter3 = from_bar_p2_;
    }
    length = to_bar_length_ + g.r3 * bar_wrap + from_bar_length_;
    dir_leave2 = dir_to_bar;
    dir_enter3 = from_bar_dir_;
    if (dir != nullptr) dir->have = false;  // phase II starts again from atan2
    if (from_bar_hits_pulley4_) {
      out.length_m = length;
      return "the rope to pulley 3 would cross pulley 4";
    }
  } else {  // phase II: straight from pulley 2 to pulley 3
    const Tangent direct =
        direct_given != nullptr ? *direct_given : calcTangent(pulley2, -R, pulley3_, R);
    if (!direct.ok) return "pulley 2 would run into pulley 3 (no rope path between them)";
    if constexpr (kFull) {
      out.leave2 = direct.p1;
      out.bar_in = out.bar_out = direct.p1;
      out.enter3 = direct.p2;
    }
    out.moment_arm_m = cross(direct.p1, direct.w);
    length = direct.length;
    dir_leave2 = dir_enter3 = directionAngle(direct.w, dir);
    if (segmentCrossesCircleFast(direct.p1, direct.p2, direct.w, Vec2{0.0, 0.0}, g.r3)) {
      out.length_m = length;
      return "the rope would cross the joint bar on the extension side";
    }
    if (segmentCrossesCircleFast(direct.p1, direct.p2, direct.w, pulley4_, R)) {
      out.length_m = length;
      return "the rope to pulley 3 would cross pulley 4";
    }
  }

  // Wrap on pulley 2, clockwise from A' (at psi2 + anchor offset) to the leaving point (at the
  // leaving direction + 90 deg).
  const double wrap2 = wrapTwoPi(psi2 + kAnchorOffset - dir_leave2 - 0.5 * kPi);
  if constexpr (kFull) out.wrap2_rad = wrap2;
  if (wrap2 > kMaxWrap2) {
    out.length_m = length;
    return "the rope would unwind past its anchor A' on pulley 2";
  }
  length += R * wrap2;

  if constexpr (kFull) {
    out.leave3 = leave3_fixed_;
    out.enter4 = enter4_;
    out.exit_length_m = exit_length_;
  }
  // Wrap on pulley 3, counter-clockwise from the arriving point (direction - 90 deg) to leave3.
  const double wrap3 = wrapTwoPi(leave3_angle_ - (dir_enter3 - 0.5 * kPi));
  if constexpr (kFull) out.wrap3_rad = wrap3;
  out.length_m = length + R * wrap3 + exit_length_;
  if (segmentCrossesCircleFast(leave3_fixed_, enter4_, exit_dir_, pulley2, R))
    return "the rope from pulley 3 to pulley 4 would cross pulley 2";
  return nullptr;
}

RopeState RopeSolver::at(double theta_rad) const {
  const double psi2 = calcPulley2Angle(g_, theta_rad);
  return at(theta_rad, std::cos(psi2), std::sin(psi2));
}

RopeState RopeSolver::at(double theta_rad, double c, double s) const {
  RopeState st;
  if (const char* why = solve(theta_rad, c, s, nullptr, static_cast<const Tangent*>(nullptr), st))
    st.invalid_reason = why;
  return st;
}

void RopeSolver::spans(const double* theta_rad, const double* c, const double* s, std::size_t count,
                       RopeDirection* dir, RopeSpan* out) const {
  constexpr std::size_t kBatch = 64;
  std::array<Tangent, kBatch> direct;
  for (std::size_t first = 0; first < count; first += kBatch) {
    const std::size_t n = std::min(kBatch, count - first);
    for (std::size_t k = 0; k < n; ++k)  // phase II's tangent, whether or not it is needed
      direct[k] =
          calcTangent(g_.r1 * Vec2{c[first + k], s[first + k]}, -g_.radius, pulley3_, g_.radius);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = first + k;
      RopeSpan& sp = out[i];
      sp = RopeSpan{};
      sp.invalid_reason = solve(theta_rad[i], c[i], s[i], dir, &direct[k], sp);
    }
  }
}

RopeState calcRopeState(const PulleyGeometry& g, double theta_rad) {
  return RopeSolver(g).at(theta_rad);
}

std::vector<ParamMeta> ropeGeometryParams(RopeExit exit) {
  const bool pose = exit == RopeExit::GuidePulley;  // seed 001's names; else seed 002's
  return {
      {"r1", pose ? "Pulley 2 distance" : "Pulley 1 distance", "r_1", units::millimetre(), 0.020,
       0.012, 0.030, 0.0005, 1,
       pose ? "Distance from the F/E joint O to the centre of pulley 2 on the arm link"
            : "Distance from the F/E joint O to the pulley on the arm link"},
      {"r2", "Rail distance", "r_2", units::millimetre(), 0.040, 0.034, 0.060, 0.0005, 1,
       pose ? "Distance from O to the guide rail of pulleys 3 and 4"
            : "Distance from O to the guide rail of the moving pulley"},
      {"r3", "Joint bar radius", "r_3", units::millimetre(), 0.003, 0.0015, 0.006, 0.0005, 1,
       "Radius of the sagittal F/E joint bar the rope lies on in phase I"},
      {"alpha", pose ? "Pulley 2 hole angle" : "Arm pulley hole angle", "alpha", units::degree(),
       degToRad(40.0), degToRad(20.0), degToRad(60.0), degToRad(1.0), 0,
       pose ? "Mounting-hole angle of pulley 2, measured back from the hole pattern's zero line"
            : "Mounting-hole angle of the arm pulley (as HIT-POSE's alpha)"},
      {"beta", pose ? "Pulley 3 angle" : "Moving pulley angle", "beta", units::degree(), 0.0,
       degToRad(-30.0), degToRad(30.0), degToRad(0.5), 1,
       pose ? "Angle of pulley 3 seen from O; its rail position is r_2 tan(beta)"
            : "Angle of the moving pulley seen from O, set by the motor for the task's PATA"},
      {"r_pulley", "Pulley radius", pose ? "r" : "R", units::millimetre(), 0.007, 0.004, 0.010,
       0.0005, 1,
       pose ? "Radius of pulleys 2, 3 and 4"
            : "Radius R_2 = R_3 of the pulleys (7 mm in HIT-SASE)"},
  };
}

PulleyGeometry ropeGeometryOf(const std::vector<double>& p, RopeExit exit) {
  constexpr std::size_t f = kRopeGeometryFirst;
  PulleyGeometry g;
  g.r1 = p[f];
  g.r2 = p[f + 1];
  g.r3 = p[f + 2];
  g.alpha = p[f + 3];
  g.beta = p[f + 4];
  g.radius = p[f + 5];
  g.exit = exit;
  return g;
}

}  // namespace exo::torque
