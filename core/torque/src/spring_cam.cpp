// Spring-cam torque generator with Bowden cable (Ding et al. 2023, seed 000 appendix; SPEC 4.1).
//
// The mechanism. An eccentric cam (a disc of radius r with geometric centre O) turns about the
// fixed axis O_1, |O O_1| = dr. Its rotation gamma is counterclockwise from the initial position
// where O O_1 is horizontal with O_1 left of O. Frame: origin O_1, x right, y up, so
// O(gamma) = dr (cos gamma, sin gamma). Both cables are fixed at the point A of the cam farthest
// from O_1, A = O + r (cos gamma, sin gamma). Two rollers of radius r_3 sit below the cam,
// symmetric about the vertical through O_1: O_2 = (w, -h) guides cable A (to the spring),
// O_3 = (-w, -h) guides cable B (to the Bowden cable and the shoulder hinge). This is the frame in
// which the appendix's l_1 = sqrt(h^2 + w^2) = |O_1 O_2| and beta_1 + gamma = angle O O_1 O_2 hold.
//
// Cable A runs from A clockwise round the cam to the tangent point B, along the crossed tangent
// B-D to the roller (it wraps the roller the other way), and on to the spring. With
// u = (O_2 - O)/l_2, n = u turned by +90 deg, rho = (r + r_3)/l_2 and sigma = sqrt(1 - rho^2):
// the common normal is v = rho u + sigma n, B = O + r v, D = O_2 - r_3 v, the cable direction is
// t = sigma u - rho n and the free length is l_3 = l_2 sigma (the appendix's sqrt(l_2^2 -
// (r+r_3)^2); a negative radicand means the roller overlaps the cam: invalid). The wrap on the cam
// is gamma - angle(v), and the cable length from A to a fixed exit point beyond the roller is
//     x_1 = r (gamma - angle(v)) + l_3 - r_3 angle(v) + const
// (the last term is the change of wrap on the roller). Its moment arm about O_1 is
//     r_1 = -(B x t)    (2-D cross product),
// and by virtual work r_1 = dx_1/dgamma exactly (tests pin it by finite differences). angle(v) is
// measured from the fixed direction O_1 O_2 with one atan2 of a unit vector, so it is continuous
// and needs no case split: both of the appendix's branches (beta_1 + gamma <= pi and > pi) are the
// same vector formula. No acos or asin: one sincos, two sqrt and one atan2 per cable.
//
// Cable B at gamma is cable A at pi - gamma (eq. A-5): x_2(gamma) = x_1(pi - gamma),
// r_2(gamma) = r_1(pi - gamma). Lowering the arm pulls cable B off the cam, so x_2 falls as gamma
// grows. Spring (eq. A-4): F_1 = k max(0, x_1 - x_10 - l_0). Cam balance (eq. 4): F_2 = F_1
// r_1/r_2; hinge torque (eq. A-6): tau = F_2 r_0. Stored energy E = k/2 max(0, x_1 - x_10 - l_0)^2.
//
// Hinge angle (SPEC 4.1 decision; docs/decisions.md D-TORQUE-1): the paper writes
// alpha = alpha_0 - (x_2 - x_20)/r_0, which taken literally raises the arm as the spring is
// compressed (x_2 falls). We use alpha = alpha_0 - |x_2 - x_20|/r_0: the hinge angle falls by
// the cable-B travel. The shoulder flexion theta is the hinge angle. Then
// dtheta/dgamma = -r_2/r_0 and tau = -dE/dtheta exactly: energy is conserved. For theta above
// alpha_0 the cam rests at gamma = 0 (cable B slack, held by the elastic rope): tau = 0, E = 0.
//
// Variant "spring_cam_paper" (D-TORQUE-2): x_1 and r_1 from the appendix formulas taken
// literally (with acos/asin and both branches). Its x_1 leaves out the wrap on the roller, so its
// r_1 differs from dx_1/dgamma by up to a few per cent and the energy does not equal the integral
// of the torque; it is kept to compare against what the authors plotted.
//
// Evaluation (speed, SPEC 8; docs/decisions.md D-TORQUE-4). The curve is wanted on a theta grid but
// the model is explicit in gamma. We tabulate x_1, x_2 and their exact slopes (r_1, -r_2) at nodes
// gamma_i = i pi/240 from 0 until the hinge angle reaches the lowest requested theta, then, for
// each theta, solve the cubic Hermite interpolant of x_2 for gamma (Newton on a cubic, no
// transcendentals) and take x_1, r_1, r_2 from the Hermite cubics at that point. Interpolation
// error is O(h^4) in travel and O(h^3) in the arms (h = 0.75 deg): below 1e-7 relative, pinned by a
// test against direct evaluation. Each node is also checked for validity (tangent exists, cables
// stay wrapped, arms positive), so an invalid set is reported with the condition and the angle
// where it first fails.

#include "exo/torque/spring_cam.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/format.hpp"
#include "exo/common/units.hpp"

namespace exo::torque {

namespace {

constexpr int kNodesPerPi = 240;          // node spacing 0.75 deg (see the header comment)
constexpr double kPaperSlopeStep = 1e-6;  // rad, central difference for the paper's dx/dgamma

// Geometry with the per-set constants precomputed.
struct CamFrame {
  CamGeometry g;
  double l1 = 0.0;            // |O_1 O_2| (m)
  double px = 0.0, py = 0.0;  // unit vector O_1 -> O_2
  double beta1 = 0.0;         // |atan(h/w)|
};

CamFrame makeFrame(const CamGeometry& g) {
  CamFrame f;
  f.g = g;
  f.l1 = std::sqrt(g.h * g.h + g.w * g.w);
  f.px = g.w / f.l1;
  f.py = -g.h / f.l1;
  f.beta1 = std::atan2(g.h, g.w);
  return f;
}

CamCable exactCable(const CamFrame& f, double gamma) {
  const CamGeometry& g = f.g;
  const double ox = g.dr * std::cos(gamma);
  const double oy = g.dr * std::sin(gamma);
  const double dx = g.w - ox;
  const double dy = -g.h - oy;
  const double l2sq = dx * dx + dy * dy;
  const double rs = g.r + g.r3;
  const double disc = l2sq - rs * rs;
  CamCable c;
  if (disc <= 0.0) {
    c.free_m = -1.0;
    return c;
  }
  const double l2 = std::sqrt(l2sq);
  const double l3 = std::sqrt(disc);
  const double ux = dx / l2, uy = dy / l2;
  const double nx = -uy, ny = ux;
  const double rho = rs / l2, sig = l3 / l2;
  const double vx = rho * ux + sig * nx, vy = rho * uy + sig * ny;
  const double tx = sig * ux - rho * nx, ty = sig * uy - rho * ny;
  const double bx = ox + g.r * vx, by = oy + g.r * vy;
  // angle(v) from the fixed direction O_1 O_2 (range (-pi/2, pi): no wrap-around), plus that
  // direction's own angle -beta_1.
  const double ang_v = -f.beta1 + std::atan2(f.px * vy - f.py * vx, f.px * vx + f.py * vy);
  c.arm_m = -(bx * ty - by * tx);
  c.wrap_rad = gamma - ang_v;
  c.free_m = l3;
  c.travel_m = g.r * c.wrap_rad + l3 - g.r3 * ang_v;
  c.cam_touch = {bx, by};
  c.roller_touch = {g.w - g.r3 * vx, -g.h - g.r3 * vy};
  return c;
}

CamCable paperCable(const CamFrame& f, double gamma) {
  const CamGeometry& g = f.g;
  const double b1 = std::abs(std::atan(g.h / g.w));
  const double l1 = f.l1;
  const bool first = b1 + gamma <= kPi;
  const double angle = first ? b1 + gamma : 2.0 * kPi - b1 - gamma;
  const double l2sq = l1 * l1 + g.dr * g.dr - 2.0 * l1 * g.dr * std::cos(angle);
  const double rs = g.r + g.r3;
  CamCable c;
  const double disc = l2sq - rs * rs;
  if (disc <= 0.0) {
    c.free_m = -1.0;
    return c;
  }
  const double l2 = std::sqrt(l2sq);
  const double l3 = std::sqrt(disc);
  const double cos_b2 = std::clamp((l1 * l1 + l2sq - g.dr * g.dr) / (2.0 * l1 * l2), -1.0, 1.0);
  const double b2 = std::abs(std::acos(cos_b2));
  const double b4 = std::abs(std::asin(std::min(1.0, rs / l2)));
  const double b5 = kPi / 2.0 - b4;
  double b3 = 0.0;
  if (first) {
    b3 = kPi - (b1 + gamma + b2);
    c.arm_m = l1 * std::sin(b2 + b4) - g.r3;
    c.travel_m = l3 + g.r * (kPi - b3 - b5);
    c.wrap_rad = kPi - b3 - b5;
  } else {
    b3 = -kPi + b1 + gamma - b2;
    c.arm_m = l1 * std::sin(-b2 + b4) - g.r3;
    c.travel_m = l3 + g.r * (kPi + b3 - b5);
    c.wrap_rad = kPi + b3 - b5;
  }
  c.free_m = l3;
  return c;
}

struct Node {
  CamCable cable;
  double slope = 0.0;  // d travel / d gamma
};

// Tabulated cable states. Node i is cam angle gamma_i = i * dg.
struct Table {
  double dg = kPi / kNodesPerPi;
  std::vector<double> xa, ma;  // x_1 and dx_1/dgamma
  std::vector<double> xb, mb;  // x_2 and dx_2/dgamma (= -r_2)
  std::vector<double> alpha;   // hinge angle (rad), strictly decreasing
  double x10 = 0.0;
};

struct SetValues {
  double k, r0, l0, alpha0;
  CamFrame frame;
};

SetValues unpack(const ParamValues& p) {
  SetValues s;
  s.k = p[kSpringK];
  s.r0 = p[kHingeR0];
  s.l0 = p[kCavityL0];
  s.alpha0 = p[kAlpha0];
  s.frame = makeFrame({p[kCamR], p[kCamDr], p[kRollerR3], p[kRollerH], p[kRollerW]});
  return s;
}

std::string atAngle(double alpha_rad, double gamma_rad) {
  return " at theta = " + formatNumber(radToDeg(alpha_rad), 4) +
         " deg (cam angle gamma = " + formatNumber(radToDeg(gamma_rad), 4) + " deg)";
}

}  // namespace

CamCable calcCamCableExact(const CamGeometry& g, double gamma_rad) {
  return exactCable(makeFrame(g), gamma_rad);
}

CamCable calcCamCablePaper(const CamGeometry& g, double gamma_rad) {
  return paperCable(makeFrame(g), gamma_rad);
}

namespace {

Node evalNode(const CamFrame& f, double gamma, bool paper) {
  Node n;
  if (!paper) {
    n.cable = exactCable(f, gamma);
    n.slope = n.cable.arm_m;
    return n;
  }
  n.cable = paperCable(f, gamma);
  const CamCable lo = paperCable(f, gamma - kPaperSlopeStep);
  const CamCable hi = paperCable(f, gamma + kPaperSlopeStep);
  n.slope = (hi.travel_m - lo.travel_m) / (2.0 * kPaperSlopeStep);
  return n;
}

// Tabulates from gamma = 0 until the hinge angle reaches theta_min. Empty string = valid.
std::string buildTable(const SetValues& s, double theta_min, bool paper, Table& t) {
  const CamFrame& f = s.frame;
  // Cable A at node i is the cable at argument j = i, cable B the cable at j = N - i (eq. A-5):
  // the two ranges overlap, so each argument is evaluated once (j from -N to 2N).
  constexpr int N = kNodesPerPi;
  std::vector<Node> cache(3 * N + 1);
  std::vector<char> have(3 * N + 1, 0);
  auto cable = [&](int j) -> const Node& {
    const auto k = static_cast<std::size_t>(j + N);
    if (!have[k]) {
      cache[k] = evalNode(f, j * t.dg, paper);
      have[k] = 1;
    }
    return cache[k];
  };
  const Node a0 = cable(0);
  const Node b0 = cable(N);
  t.x10 = a0.cable.travel_m;
  for (auto* v : {&t.xa, &t.ma, &t.xb, &t.mb, &t.alpha}) v->reserve(2 * kNodesPerPi + 2);
  const double x20 = b0.cable.travel_m;
  for (int i = 0;; ++i) {
    const double gamma = i * t.dg;
    const Node& a = cable(i);
    const Node& b = cable(N - i);
    const double alpha =
        i == 0 ? s.alpha0 : s.alpha0 - std::abs(b.cable.travel_m - x20) / s.r0;  // D-TORQUE-1
    const auto where = [&] { return atAngle(alpha, gamma); };  // built only for a message
    if (a.cable.free_m < 0.0 || b.cable.free_m < 0.0)
      return std::string("negative square root in l_3 = sqrt(l_2^2 - (r + r_3)^2): the ") +
             (a.cable.free_m < 0.0 ? "spring-side" : "hinge-side") + " roller overlaps the cam" +
             where();
    if (a.cable.wrap_rad <= 0.0)
      return "cable A is not wrapped on the cam (wrap angle " +
             formatNumber(radToDeg(a.cable.wrap_rad), 4) +
             " deg): the rollers are too far from the cam for its radius" + where();
    if (a.cable.wrap_rad >= 2.0 * kPi)
      return "cable A would wrap more than one full turn on the cam" + where();
    if (b.cable.wrap_rad <= 0.0)
      return "cable B unwinds completely from the cam (its wrap angle reaches 0): the cam cannot "
             "pay out enough cable to lower the arm; increase r or dr, or decrease r0" +
             where();
    if (b.cable.wrap_rad >= 2.0 * kPi)
      return "cable B would wrap more than one full turn on the cam" + where();
    if (b.slope <= 0.0)
      return "the moment arm of cable B about the cam axis vanishes (r_2 = " +
             formatNumber(b.cable.arm_m * 1e3, 4) + " mm): the hinge would stop driving the cam" +
             where();
    const bool loaded = a.cable.travel_m - t.x10 > s.l0;
    if (loaded && a.slope <= 0.0)
      return "cable A crosses the cam axis (r_1 = " + formatNumber(a.cable.arm_m * 1e3, 4) +
             " mm): the spring would turn the cam past dead centre" + where();
    t.xa.push_back(a.cable.travel_m);
    t.ma.push_back(a.slope);
    t.xb.push_back(b.cable.travel_m);
    t.mb.push_back(-b.slope);
    t.alpha.push_back(alpha);
    if (alpha <= theta_min) return {};
    if (i >= 2 * N)
      return "the cam would have to turn more than a full revolution to lower the arm to theta = " +
             formatNumber(radToDeg(theta_min), 4) + " deg (it reaches " +
             formatNumber(radToDeg(alpha), 4) + " deg)";
  }
}

// Cubic Hermite on [0, 1] with end values x0, x1 and end slopes s0, s1 (per unit t); the
// curve loop evaluates the same cubics in power form.
double hermite(double t, double x0, double s0, double x1, double s1) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * x0 + (t3 - 2 * t2 + t) * s0 + (-2 * t3 + 3 * t2) * x1 +
         (t3 - t2) * s1;
}

}  // namespace

std::string SpringCam::id() const {
  return variant_ == Variant::ExactTangent ? "spring_cam" : "spring_cam_paper";
}

std::string SpringCam::title() const {
  return variant_ == Variant::ExactTangent
             ? "Spring-cam with Bowden cable (Ding et al. 2023), exact tangent geometry"
             : "Spring-cam with Bowden cable (Ding et al. 2023), appendix formulas as printed";
}

const std::vector<ParamMeta>& SpringCam::params() const {
  return springCamParams();
}

std::string SpringCam::findParamsProblem(const ParamValues& p) const {
  std::string problem = findRangeProblem(*this, p);
  if (!problem.empty()) return problem;
  Table t;
  return buildTable(unpack(p), 0.0, variant_ == Variant::PaperFormula, t);
}

Curve SpringCam::calcCurve(const ParamValues& p, const std::vector<double>& theta_rad) const {
  Curve curve;
  curve.theta_rad = theta_rad;
  curve.invalid_reason = findRangeProblem(*this, p);
  if (!curve.valid()) return curve;
  double theta_min = kPi;
  for (double th : theta_rad) {
    if (!std::isfinite(th) || th < -1e-12 || th > kPi + 1e-12) {
      curve.invalid_reason = "shoulder angle theta = " + formatNumber(radToDeg(th)) +
                             " deg is outside the model's range 0 to 180 deg";
      return curve;
    }
    theta_min = std::min(theta_min, th);
  }
  const SetValues s = unpack(p);
  const bool paper = variant_ == Variant::PaperFormula;
  Table t;
  curve.invalid_reason = buildTable(s, std::max(0.0, theta_min), paper, t);
  if (!curve.valid()) return curve;

  curve.torque_Nm.resize(theta_rad.size());
  curve.energy_J.resize(theta_rad.size());
  const std::size_t last = t.alpha.size() - 1;
  std::size_t hint = 0;
  for (std::size_t q = 0; q < theta_rad.size(); ++q) {
    const double theta = theta_rad[q];
    if (theta >= s.alpha0 || last == 0) {  // cam at rest, cable B slack: no torque, no energy
      curve.torque_Nm[q] = 0.0;
      curve.energy_J[q] = 0.0;
      continue;
    }
    // Interval i with alpha[i] >= theta >= alpha[i+1] (alpha strictly decreasing): the previous
    // sample's interval or its neighbour when the grid is sorted, else a binary search.
    std::size_t i = hint;
    if (!(t.alpha[i] >= theta && theta >= t.alpha[i + 1])) {
      if (i + 2 <= last && t.alpha[i + 1] >= theta && theta >= t.alpha[i + 2]) {
        ++i;
      } else if (i > 0 && t.alpha[i - 1] >= theta && theta >= t.alpha[i]) {
        --i;
      } else {
        const auto it = std::lower_bound(t.alpha.begin(), t.alpha.end(), theta,
                                         [](double a, double th) { return a > th; });
        i = it == t.alpha.begin() ? 0 : static_cast<std::size_t>(it - t.alpha.begin()) - 1;
        i = std::min(i, last - 1);
      }
    }
    hint = i;
    const double dg = t.dg;
    const double xb0 = t.xb[i], xb1 = t.xb[i + 1];
    const double sb0 = t.mb[i] * dg, sb1 = t.mb[i + 1] * dg;
    const double x20 = t.xb[0];
    const double target = x20 - s.r0 * (s.alpha0 - theta);
    // Newton on the monotone cubic, started from the linear interpolate; bisection guard.
    double lo = 0.0, hi = 1.0;
    // Start from the Hermite interpolant of the inverse map u(x_2) (its end slopes are the
    // reciprocals of x_2's), accurate to O(h^4): Newton then needs one or two steps.
    const double dx = xb1 - xb0;
    const double X = std::clamp((target - xb0) / dx, 0.0, 1.0);
    double u = std::clamp(hermite(X, 0.0, dx / sb0, 1.0, dx / sb1), 0.0, 1.0);
    // The cubic in power form, x_2(u) - target = f0 + u (sb0 + u (c2 + u c3)): a Horner step per
    // evaluation instead of four basis polynomials (D-BENCH-4).
    const double f0 = xb0 - target;
    const double c2 = 3.0 * dx - 2.0 * sb0 - sb1, c3 = sb0 + sb1 - 2.0 * dx;
    for (int iter = 0; iter < 60; ++iter) {
      const double fval = f0 + u * (sb0 + u * (c2 + u * c3));
      if (fval > 0.0)
        lo = u;
      else
        hi = u;  // x_2 decreases with u
      const double d = sb0 + u * (2.0 * c2 + 3.0 * c3 * u);
      const double step = d < 0.0 ? -fval / d : INFINITY;
      // Newton converges quadratically (error after a step ~ step^2 for this smooth cubic), so
      // a step below 1e-6 leaves an error below ~1e-12 of a 0.75 deg node interval: far below
      // any printed or fitted precision. Bisection when Newton leaves the bracket.
      if (std::abs(step) < 1e-6) {
        u = std::clamp(u + step, 0.0, 1.0);
        break;
      }
      const double next = u + step;
      u = (next > lo && next < hi) ? next : 0.5 * (lo + hi);
    }
    double x1 = 0.0, r1 = 0.0, r2 = 0.0;
    if (!paper) {
      const double sa0 = t.ma[i] * dg, sa1 = t.ma[i + 1] * dg;
      const double da = t.xa[i + 1] - t.xa[i];
      const double a2 = 3.0 * da - 2.0 * sa0 - sa1, a3 = sa0 + sa1 - 2.0 * da;
      x1 = t.xa[i] + u * (sa0 + u * (a2 + u * a3));
      r1 = (sa0 + u * (2.0 * a2 + 3.0 * a3 * u)) / dg;
      r2 = -(sb0 + u * (2.0 * c2 + 3.0 * c3 * u)) / dg;
    } else {
      const double gamma = (static_cast<double>(i) + u) * dg;
      const CamCable a = paperCable(s.frame, gamma);
      const CamCable b = paperCable(s.frame, kPi - gamma);
      x1 = a.travel_m;
      r1 = a.arm_m;
      r2 = b.arm_m;
    }
    const double ext = x1 - t.x10 - s.l0;
    if (ext <= 0.0) {
      curve.torque_Nm[q] = 0.0;
      curve.energy_J[q] = 0.0;
    } else {
      curve.torque_Nm[q] = s.k * ext * r1 / r2 * s.r0;
      curve.energy_J[q] = 0.5 * s.k * ext * ext;
    }
  }
  return curve;
}

const std::vector<ParamMeta>& springCamParams() {
  // Defaults: the shipped preset geometry (assets/presets/spring_cam.json, D-TORQUE-3).
  static const std::vector<ParamMeta> params{
      {"k", "Spring stiffness", "k", units::newtonPerMm(), 13500.0, 1000.0, 60000.0, 500.0, 1,
       "Compression spring stiffness; the paper's spring is 13.5 N/mm"},
      {"r0", "Hinge radius", "r_0", units::millimetre(), 0.025, 0.010, 0.050, 0.0005, 1,
       "Radius of the shoulder hinge pulley driven by cable B (paper: 25 mm, 50 mm diameter)"},
      {"r", "Cam radius", "r", units::millimetre(), 0.010539, 0.005, 0.060, 0.0005, 1,
       "Radius of the eccentric cam disc"},
      {"dr", "Cam eccentricity", "dr", units::millimetre(), 0.025, 0.0, 0.040, 0.0005, 1,
       "Distance from the cam's geometric centre O to its rotation axis O_1"},
      {"r3", "Roller radius", "r_3", units::millimetre(), 0.005099, 0.001, 0.020, 0.0005, 1,
       "Radius of the two cable rollers"},
      {"h", "Roller depth", "h", units::millimetre(), 0.010, 0.005, 0.150, 0.0005, 1,
       "Vertical distance of each roller centre below the cam axis O_1"},
      {"w", "Roller half-spacing", "w", units::millimetre(), 0.040596, 0.005, 0.150, 0.0005, 1,
       "Horizontal distance of each roller centre from the vertical through O_1"},
      {"l0", "Extra cavity", "l_0", units::millimetre(), 0.020448, 0.0, 0.080, 0.0005, 1,
       "Cable-A travel before the spring starts to compress (sets where the torque begins)"},
      {"alpha_0", "Initial hinge angle", "alpha_0", units::degree(), 2.598507, degToRad(120.0),
       degToRad(200.0), degToRad(1.0), 1,
       "Hinge angle at cam angle 0 (spring relaxed, arm up); shifts the curve sideways"},
  };
  return params;
}

}  // namespace exo::torque
