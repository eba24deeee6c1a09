// The spring-cam at one shoulder angle (spring_cam.hpp, CamPose). The curve (spring_cam.cpp)
// interpolates a table of cam angles for speed; a drawing wants one angle exactly, so here the
// cam angle gamma is found by bisection on the same cable functions (calcCamCableExact /
// calcCamCablePaper): the hinge angle alpha_0 - |x_2(gamma) - x_20| / r_0 falls monotonically
// with gamma wherever the set is valid (r_2 > 0), so the first node interval where it passes
// theta brackets the root.

#include <algorithm>
#include <cmath>

#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/spring_cam.hpp"

namespace exo::torque {

CamPose calcCamPose(const ParamValues& p, double theta_rad, bool paper) {
  CamPose pose;
  if (p.size() != kSpringCamParamCount) {
    pose.invalid_reason = "a spring-cam pose needs the " + std::to_string(kSpringCamParamCount) +
                          " spring-cam parameters, got " + std::to_string(p.size());
    return pose;
  }
  const CamGeometry g{p[kCamR], p[kCamDr], p[kRollerR3], p[kRollerH], p[kRollerW]};
  const double r0 = p[kHingeR0], alpha0 = p[kAlpha0], l0 = p[kCavityL0];
  const auto cable = [&](double gamma) {
    return paper ? calcCamCablePaper(g, gamma) : calcCamCableExact(g, gamma);
  };
  const double x10 = cable(0.0).travel_m;
  const double x20 = cable(kPi).travel_m;
  // Hinge angle at cam angle gamma (D-TORQUE-1).
  const auto hinge = [&](double gamma) {
    return alpha0 - std::abs(cable(kPi - gamma).travel_m - x20) / r0;
  };
  double gamma = 0.0;
  if (theta_rad >= alpha0) {
    pose.at_rest = true;
  } else {
    constexpr int kSteps = 480;  // two turns' worth of 0.75 deg nodes, as the curve's table
    const double dg = kPi / 240.0;
    double lo = 0.0, hi = -1.0;
    for (int i = 1; i <= kSteps; ++i) {
      const CamCable b = cable(kPi - i * dg);
      if (b.free_m < 0.0) break;
      if (hinge(i * dg) <= theta_rad) {
        lo = (i - 1) * dg;
        hi = i * dg;
        break;
      }
    }
    if (hi < 0.0) {
      pose.invalid_reason =
          "the cam cannot lower the arm to theta = " + formatNumber(radToDeg(theta_rad), 4) +
          " deg";
      return pose;
    }
    for (int it = 0; it < 80 && hi - lo > 1e-13; ++it) {
      const double mid = 0.5 * (lo + hi);
      (hinge(mid) > theta_rad ? lo : hi) = mid;
    }
    gamma = 0.5 * (lo + hi);
  }
  pose.gamma_rad = gamma;
  pose.cable_a = calcCamCableExact(g, gamma);
  pose.cable_b = calcCamCableExact(g, kPi - gamma);
  if (pose.cable_a.free_m < 0.0 || pose.cable_b.free_m < 0.0) {
    pose.invalid_reason =
        "a roller overlaps the cam at gamma = " + formatNumber(radToDeg(gamma), 4) + " deg";
    return pose;
  }
  const CamCable a = cable(gamma), b = cable(kPi - gamma);
  pose.arm_a_m = a.arm_m;
  pose.arm_b_m = b.arm_m;
  pose.pull_m = a.travel_m - x10;
  pose.compression_m = std::max(0.0, pose.pull_m - l0);
  return pose;
}

}  // namespace exo::torque
