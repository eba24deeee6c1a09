// Trapezoidal move planning (see trapezoid.hpp).
#include "exo/control/trapezoid.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/check.hpp"

namespace exo::control {

TrapezoidProfile::TrapezoidProfile(double position) : target_(position) {}

TrapezoidProfile TrapezoidProfile::plan(double t0, double x0, double v0, double x1,
                                        const MotionLimits& lim) {
  requirePositive("Profile velocity limit", "max_velocity", lim.max_velocity, "");
  requirePositive("Profile acceleration limit", "max_acceleration", lim.max_acceleration, "");
  const double a = lim.max_acceleration, vmax = lim.max_velocity;
  TrapezoidProfile prof(x1);
  prof.t0_ = t0;
  v0 = std::clamp(v0, -vmax, vmax);
  double x = x0, v = v0;
  auto push = [&](double dur, double acc) {
    if (dur <= 0.0) return;
    prof.pieces_.push_back({dur, x, v, acc});
    x += v * dur + 0.5 * acc * dur * dur;
    v += acc * dur;
  };
  const double s0 = (x1 >= x0) ? 1.0 : -1.0;
  const double w0 = s0 * v, u1 = s0 * (x1 - x0);
  if (w0 < 0.0 || w0 * w0 / (2.0 * a) > u1) {  // cannot stop in time, or moving away: brake
    push(std::abs(v) / a, v > 0 ? -a : a);
    v = 0.0;
  }
  const double s = (x1 >= x) ? 1.0 : -1.0;
  const double w = s * v, u = s * (x1 - x);  // now 0 <= w and w^2/2a <= u
  double vp = std::sqrt((2.0 * a * u + w * w) / 2.0);
  double cruise = 0.0;
  if (vp > vmax) {
    vp = vmax;
    cruise = (u - (vmax * vmax - w * w) / (2.0 * a) - vmax * vmax / (2.0 * a)) / vmax;
  }
  push((vp - w) / a, s * a);
  push(cruise, 0.0);
  push(vp / a, -s * a);
  return prof;
}

double TrapezoidProfile::endTime() const {
  double t = t0_;
  for (const auto& p : pieces_) t += p.duration;
  return t;
}

ProfileSample TrapezoidProfile::at(double t) const {
  double start = t0_;
  if (t < start || pieces_.empty()) {
    if (pieces_.empty()) return {target_, 0.0, 0.0};
    return {pieces_.front().x0, pieces_.front().v0, 0.0};
  }
  for (const auto& p : pieces_) {
    if (t < start + p.duration) {
      const double tau = t - start;
      return {p.x0 + p.v0 * tau + 0.5 * p.a * tau * tau, p.v0 + p.a * tau, p.a};
    }
    start += p.duration;
  }
  return {target_, 0.0, 0.0};  // exact target at the end: no round-off drift
}

double calcMoveTime(double distance, const MotionLimits& lim) {
  const double d = std::abs(distance), a = lim.max_acceleration, v = lim.max_velocity;
  if (d * a <= v * v) return 2.0 * std::sqrt(d / a);
  return d / v + v / a;
}

}  // namespace exo::control
