#pragma once
// Trapezoidal move of the motor angle: accelerate at a_max, cruise at v_max, decelerate at
// a_max, end at rest on the target. A new target during a move is planned from the current
// reference position and velocity: if the reference cannot stop before the new target (or is
// moving away from it) it first brakes to rest, then moves rest to rest. Units: rad, rad/s,
// rad/s^2, s (or any consistent set).

#include <vector>

namespace exo::control {

struct MotionLimits {
  double max_velocity = 0.0;      ///< > 0
  double max_acceleration = 0.0;  ///< > 0
};

struct ProfileSample {
  double position = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;
};

class TrapezoidProfile {
 public:
  /// At rest at `position` for all time.
  explicit TrapezoidProfile(double position = 0.0);
  /// From (x0, v0) at time t0 to rest at x1. |v0| above max_velocity is clamped to it.
  /// InputError unless the limits are finite and positive.
  static TrapezoidProfile plan(double t0_s, double x0, double v0, double x1,
                               const MotionLimits& lim);

  ProfileSample at(double t_s) const;
  double startTime() const { return t0_; }
  double endTime() const;
  double target() const { return target_; }

 private:
  struct Piece {
    double duration, x0, v0, a;
  };
  double t0_ = 0.0;
  double target_ = 0.0;
  std::vector<Piece> pieces_;
};

/// Duration of a rest-to-rest move over `distance` (closed form, for checks and summaries).
double calcMoveTime(double distance, const MotionLimits& lim);

}  // namespace exo::control
