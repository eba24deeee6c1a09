// The HIT-POSE pulley/wire torque generator (seed 001, SPEC 4.2): spring model and curve.
//
// A parallel group of three springs (K = 3 k_s) is in series with the rope from A' (on pulley 2,
// which turns with the arm) to B' (on pulley 4). When the arm is lowered the rope path A'B'
// lengthens and the springs stretch by the same amount, so (seed 001 eq. 2-3)
//
//     F_s = K dL,   dL(theta) = L_A'B'(theta) - L_A'B'(theta_max) + L_i,   theta_max = 170 deg,
//
// with L_i the pretension set by the tuning screw. The torque on the arm is tau = F_s L_exo
// (eq. 1), L_exo the signed perpendicular distance from O to the rope leaving pulley 2
// (pulley_geometry.cpp). The spring's stored energy is E = 1/2 K dL^2. Since
// dL_A'B'/dtheta = -L_exo exactly, tau = -dE/dtheta: the energy released while the arm rises from
// theta to theta' equals the integral of tau over [theta, theta'] (E(theta) - E(theta') =
// integral of tau), which the tests check to 1 % and with finite differences.
//
// Above 170 deg the path may be shorter than at 170 deg; dL stays positive for the defaults
// (L_i = 30 mm). Should dL reach zero the rope goes slack and pulls nothing (F_s = 0, E = 0): a
// valid state, not an error. A set whose extension exceeds the spring group's travel, or whose
// rope path does not exist at some angle, is invalid, with the reason and the angle.
//
// Beyond the PATA the moment arm shrinks as pulley 2 comes round towards pulley 3; for a large
// beta it crosses zero below 170 deg and the torque turns slightly negative near the top: the
// rope passes over the centre of the joint (D-TORQUE-B-4).

#include "exo/torque/pulley.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "exo/common/format.hpp"
#include "exo/common/grid_trig.hpp"

namespace exo::torque {
namespace {

std::string degText(double rad) {
  return formatNumber(radToDeg(rad), 5) + " deg";
}

std::vector<ParamMeta> makePulleyParams() {
  std::vector<ParamMeta> m = {
      {"k", "Spring stiffness", "K", units::newtonPerMm(), 12000.0, 1000.0, 40000.0, 500.0, 1,
       "Stiffness of the parallel group of three springs, K = 3 k_s (as in HIT-POSE)"},
      {"li", "Initial extension", "L_i", units::millimetre(), 0.030, 0.0, 0.080, 0.0005, 1,
       "Spring extension at the 170 deg safety limit, set by the pretension screw"},
      {"travel_max", "Spring travel", "dL_max", units::millimetre(), 0.100, 0.020, 0.300, 0.001, 0,
       "Largest extension the spring group allows; beyond it the set is invalid"},
  };
  const std::vector<ParamMeta> rope = ropeGeometryParams(RopeExit::GuidePulley);  // shared ranges
  m.insert(m.begin() + kRopeGeometryFirst, rope.begin(), rope.end());
  return m;
}

}  // namespace

std::vector<double> makeUniformGrid(std::size_t n) {
  std::vector<double> g(std::max<std::size_t>(n, 2));
  const double step = kPi / static_cast<double>(g.size() - 1);
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = step * static_cast<double>(i);
  g.back() = kPi;
  return g;
}

PulleyGeometry pulleyGeometryOf(const ParamValues& p) {
  static_assert(pulley_param::kR1 == kRopeGeometryFirst &&
                pulley_param::kRadius == kRopeGeometryFirst + 5);
  return ropeGeometryOf(p, RopeExit::GuidePulley);
}

Curve calcRopeCurve(const PulleyGeometry& g, const RopeSpring& s,
                    const std::vector<double>& theta_rad) {
  Curve c;
  c.theta_rad = theta_rad;
  c.torque_Nm.resize(theta_rad.size());
  c.energy_J.resize(theta_rad.size());
  const RopeSolver solver(g);
  // On a uniform grid, cos and sin of pulley 2's angle come from one sincos per block of
  // kTrigBlock samples and the grid's step table (grid_trig.hpp), and the rope's direction angle
  // is carried from sample to sample (RopeDirection), taken from atan2 again every 64 samples
  // (drift below 64 half-ulps of 2 pi, 3e-14 rad). docs/decisions.md D-BENCH-2, D-BENCH-3.
  const std::size_t n = theta_rad.size();
  const double h = findGridStep(theta_rad);
  const TrigSteps* steps = h > 0.0 ? &getTrigSteps(h) : nullptr;
  RopeDirection dir;
  constexpr std::size_t kChunk = 64;  // samples per RopeSolver::spans call and per atan2
  std::array<double, kChunk> cos_psi, sin_psi;
  std::array<RopeSpan, kChunk> spans;
  for (std::size_t b = 0; b < n && c.valid(); b += kTrigBlock) {
    const std::size_t count = std::min(kTrigBlock, n - b);
    const bool table = steps != nullptr && isBlockOnSteps(theta_rad.data() + b, count, *steps);
    const double psi_a = calcPulley2Angle(g, theta_rad[b]);
    const double ca = std::cos(psi_a), sa = std::sin(psi_a);
    for (std::size_t first = 0; first < count && c.valid(); first += kChunk) {
      const std::size_t m = std::min(kChunk, count - first);
      for (std::size_t k = 0; k < m; ++k) {
        if (table) {
          const double ck = steps->cos_kh[first + k], sk = steps->sin_kh[first + k];
          cos_psi[k] = ca * ck - sa * sk;
          sin_psi[k] = sa * ck + ca * sk;
        } else {
          const double psi = calcPulley2Angle(g, theta_rad[b + first + k]);
          cos_psi[k] = std::cos(psi);
          sin_psi[k] = std::sin(psi);
        }
      }
      dir.have = false;
      solver.spans(theta_rad.data() + b + first, cos_psi.data(), sin_psi.data(), m,
                   table ? &dir : nullptr, spans.data());
      for (std::size_t k = 0; k < m; ++k) {
        const std::size_t i = b + first + k;
        const RopeSpan& st = spans[k];
        if (!st.valid()) {
          c.invalid_reason = "at theta = " + degText(theta_rad[i]) + ": " + st.invalid_reason;
          break;
        }
        const double ext = std::max(0.0, st.length_m - s.length_ref_m + s.offset_m);
        if (ext > s.travel_max_m) {
          c.invalid_reason = "at theta = " + degText(theta_rad[i]) +
                             ": the spring group would pass its travel (extension " +
                             formatNumber(ext * 1000.0, 4) + " mm > travel_max " +
                             formatNumber(s.travel_max_m * 1000.0, 4) + " mm)";
          break;
        }
        const double force = s.stiffness_N_per_m * ext;
        c.torque_Nm[i] = force * st.moment_arm_m;
        c.energy_J[i] = 0.5 * s.stiffness_N_per_m * ext * ext;
      }
    }
  }
  if (!c.valid()) {
    c.torque_Nm.clear();
    c.energy_J.clear();
  }
  return c;
}

std::optional<double> calcBarLeaveAngle(const PulleyGeometry& g, double theta_end_rad) {
  const RopeSolver solver(g);
  const double step = degToRad(0.5);
  RopeState prev = solver.at(0.0);
  if (!prev.valid()) return std::nullopt;
  for (double a = step; a <= theta_end_rad + 1e-12; a += step) {
    const double b = std::min(a, theta_end_rad);
    const RopeState cur = solver.at(b);
    if (!cur.valid()) return std::nullopt;
    if (prev.on_bar && !cur.on_bar) {
      double lo = b - step, hi = b;  // on the bar at lo, off at hi
      while (hi - lo > 1e-10) {
        const double mid = 0.5 * (lo + hi);
        (solver.at(mid).on_bar ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    prev = cur;
  }
  return std::nullopt;
}

CurvePeak findCurvePeak(const Curve& c) {
  CurvePeak pk;
  if (!c.valid() || c.torque_Nm.empty()) return pk;
  const auto& t = c.torque_Nm;
  const std::size_t i = static_cast<std::size_t>(std::max_element(t.begin(), t.end()) - t.begin());
  pk.torque_Nm = t[i];
  pk.angle_rad = c.theta_rad[i];
  if (i > 0 && i + 1 < t.size()) {
    // Parabola through three samples (uniform or not) for a sub-sample PATA.
    const double x0 = c.theta_rad[i - 1], x1 = c.theta_rad[i], x2 = c.theta_rad[i + 1];
    const double y0 = t[i - 1], y1 = t[i], y2 = t[i + 1];
    const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
    const double a = (d12 - d01) / (x2 - x0);
    if (a < 0.0) {
      const double b = d01 - a * (x0 + x1);
      const double xv = std::clamp(-b / (2.0 * a), x0, x2);
      pk.angle_rad = xv;
      pk.torque_Nm = y1 + (xv - x1) * (d01 + a * (xv - x0));
      pk.torque_Nm = std::max(pk.torque_Nm, y1);
    }
  }
  return pk;
}

std::string PulleyMechanism::title() const {
  return "Pulley/wire generator with adjustable PATA (Tian et al. 2025, HIT-POSE)";
}

const std::vector<ParamMeta>& PulleyMechanism::params() const {
  static const std::vector<ParamMeta> metas = makePulleyParams();
  return metas;
}

namespace {

RopeSpring pulleySpring(const PulleyGeometry& g, const ParamValues& p, std::string& why) {
  using namespace pulley_param;
  RopeSpring s;
  s.stiffness_N_per_m = p[kK];
  s.offset_m = p[kLi];
  s.travel_max_m = p[kTravel];
  const RopeState ref = calcRopeState(g, kPulleyThetaMax);
  if (!ref.valid()) why = "at theta = 170 deg: " + ref.invalid_reason;
  s.length_ref_m = ref.length_m;
  return s;
}

}  // namespace

Curve PulleyMechanism::calcCurve(const ParamValues& p, const std::vector<double>& theta_rad) const {
  Curve bad;
  bad.theta_rad = theta_rad;
  if (std::string why = findRangeProblem(*this, p); !why.empty()) {
    bad.invalid_reason = why;
    return bad;
  }
  const PulleyGeometry g = pulleyGeometryOf(p);
  if (std::string why = findPulleyLayoutProblem(g); !why.empty()) {
    bad.invalid_reason = why;
    return bad;
  }
  std::string why;
  const RopeSpring s = pulleySpring(g, p, why);
  if (!why.empty()) {
    bad.invalid_reason = why;
    return bad;
  }
  return calcRopeCurve(g, s, theta_rad);
}

std::string PulleyMechanism::findParamsProblem(const ParamValues& p) const {
  return calcCurve(p, makeUniformGrid(361)).invalid_reason;  // every 0.5 deg of [0, pi]
}

std::optional<double> PulleyMechanism::calcCriticalAngle(const ParamValues& p) const {
  if (!findRangeProblem(*this, p).empty()) return std::nullopt;
  return calcBarLeaveAngle(pulleyGeometryOf(p));
}

}  // namespace exo::torque
