#pragma once
// Planar geometry of the pulley/wire torque generator of HIT-POSE (seed 001, SPEC 4.2), also
// the rope path of the motorised HIT-SASE generator (seed 002, SPEC 4.3). The construction and
// why it satisfies the paper's facts are explained at the top of pulley_geometry.cpp and in
// docs/decisions.md (D-TORQUE-B-1 to -4).
//
// Frame: the torso (carbon shell) frame. Origin at the sagittal F/E joint O, x forward, y up,
// metres; angles in rad, counter-clockwise positive. The arm at flexion theta points along
// (sin theta, -cos theta) (SPEC 2: 0 = hanging, pi/2 = forward, pi = straight up).

#include <string>
#include <vector>

#include "exo/common/param.hpp"
#include "exo/torque/vec2.hpp"

namespace exo::torque {

/// Where the rope goes after pulley 3 (it ends at B' on pulley 4 in both cases).
enum class RopeExit {
  /// HIT-POSE: pulley 4 rides on the rail with pulley 3, kGuideSpacing below it; the segment
  /// between them is constant.
  GuidePulley,
  /// HIT-SASE: pulley 4 is fixed on the rail where pulley 3 starts (beta = -30 deg), touching
  /// it there; the rope crosses between them on the inner tangent l_p (seed 002 eq. 3-4).
  FixedPulley,
};

/// Centre spacing of pulleys 3 and 4 in the GuidePulley layout (m).
inline constexpr double kGuideSpacing = 0.020;

/// The design values that place the circles. SI units.
struct PulleyGeometry {
  double r1 = 0.020;                  ///< distance from O to the centre of pulley 2 (m)
  double r2 = 0.040;                  ///< distance from O to the guide rail (m)
  double r3 = 0.003;                  ///< radius of the F/E joint bar, centred on O (m)
  double alpha = 0.6981317007977318;  ///< mounting-hole angle of pulley 2 (rad), 40 deg
  double beta = 0.0;      ///< angle of pulley 3 seen from O (rad); rail coordinate r2 tan(beta)
  double radius = 0.007;  ///< radius of pulleys 2, 3 and 4 (m)
  RopeExit exit = RopeExit::GuidePulley;
};

/// The rope path at one arm angle, from A' (anchored on pulley 2) to B' (on pulley 4).
/// Points are in the torso frame (m); wrap angles (rad) are non-negative.
struct RopeState {
  Vec2 pulley2;                ///< centre of pulley 2 (moves with the arm)
  Vec2 pulley3;                ///< centre of pulley 3 (on the rail)
  Vec2 pulley4;                ///< centre of pulley 4
  Vec2 anchor;                 ///< A': the rope's end, fixed on the rim of pulley 2
  Vec2 leave2;                 ///< where the rope leaves pulley 2 (tangent point)
  Vec2 bar_in;                 ///< where the rope meets the joint bar (phase I; else = leave2)
  Vec2 bar_out;                ///< where it leaves the bar (phase I; else = leave2)
  Vec2 enter3;                 ///< tangent point where the rope reaches pulley 3
  Vec2 leave3;                 ///< where it leaves pulley 3
  Vec2 enter4;                 ///< B': where it reaches pulley 4
  double wrap2_rad = 0.0;      ///< arc on pulley 2 from A' (clockwise)
  double wrap_bar_rad = 0.0;   ///< arc on the bar (counter-clockwise), 0 in phase II
  double wrap3_rad = 0.0;      ///< arc on pulley 3 (counter-clockwise)
  bool on_bar = false;         ///< phase I: the rope lies on the joint bar
  double length_m = 0.0;       ///< L_A'B', rope length from A' to B'
  double exit_length_m = 0.0;  ///< length of the segment pulley 3 -> pulley 4 (l_p for FixedPulley)
  double moment_arm_m = 0.0;   ///< L_exo: signed distance from O to the rope leaving pulley 2,
                               ///< positive when the tension lifts the arm
  std::string invalid_reason;  ///< empty when the rope path exists; otherwise why (no angle)
  bool valid() const { return invalid_reason.empty(); }
};

/// Where the six rope-geometry parameters sit in a rope generator's parameter list: r1, r2, r3,
/// alpha, beta, r_pulley, consecutive from this index (both generators: after K and L_i / l_0).
inline constexpr std::size_t kRopeGeometryFirst = 2;

/// The metadata of the six rope-geometry parameters both rope generators share (keys "r1",
/// "r2", "r3", "alpha", "beta", "r_pulley"), with one set of defaults and ranges; the labels
/// name the pulleys as each device's paper does (`exit`: GuidePulley = HIT-POSE, seed 001;
/// FixedPulley = HIT-SASE, seed 002).
std::vector<ParamMeta> ropeGeometryParams(RopeExit exit);

/// The rope layout of a rope generator's values: the six parameters from kRopeGeometryFirst.
PulleyGeometry ropeGeometryOf(const std::vector<double>& values, RopeExit exit);

/// Checks that do not depend on the arm angle (circles that overlap at every angle). Empty
/// when fine, otherwise the reason naming the parameters.
std::string findPulleyLayoutProblem(const PulleyGeometry& g);

/// Pulley 3's position on the guide rail, y = r2 tan(beta) (m): where the rail puts it for the
/// angle beta seen from O (D-TORQUE-B-2).
double calcRailPosition(double r2_m, double beta_rad);

/// What a torque curve needs of the rope at one angle (RopeSolver::span): no drawing points and
/// no message, so the curve's inner loop builds no string (docs/decisions.md D-BENCH-2).
struct RopeSpan {
  double length_m = 0.0;      ///< L_A'B'
  double moment_arm_m = 0.0;  ///< L_exo
  bool on_bar = false;
  const char* invalid_reason = nullptr;  ///< null when the path exists; else RopeState's text
  bool valid() const { return invalid_reason == nullptr; }
};

/// The direction of the rope leaving pulley 2 at the previous sample of a curve, so that the
/// next sample's direction angle is that angle plus the small turn between the two directions
/// (an odd series, no atan2). RopeSolver::span reads and updates it; a caller resets it
/// (`have = false`) wherever it wants the angle from atan2 again.
struct RopeDirection {
  double wx = 0.0, wy = 0.0;  ///< unit direction of the straight piece from pulley 2 (phase II)
  double angle_rad = 0.0;     ///< its direction angle
  bool have = false;
};

/// Evaluates the rope path at many angles for one geometry: everything that does not move with
/// the arm (pulleys 3 and 4, the bar-to-pulley-3 tangent, the exit segment) is computed once.
class RopeSolver {
 public:
  explicit RopeSolver(const PulleyGeometry& g);
  /// The rope path at shoulder flexion `theta_rad` (see calcRopeState).
  RopeState at(double theta_rad) const;
  /// The same with cos and sin of calcPulley2Angle(theta_rad) given by a caller that steps them
  /// along a uniform grid (calcRopeCurve), saving the one sincos per sample.
  RopeState at(double theta_rad, double cos_psi2, double sin_psi2) const;
  /// Length, moment arm and validity only, at `count` angles given with cos and sin of their
  /// calcPulley2Angle: the same construction as at() (one implementation), for a curve. The
  /// straight piece from pulley 2 to pulley 3 is solved first for every angle, in one short loop
  /// whose square roots the processor overlaps, then the rest angle by angle. `dir`, when given,
  /// carries the rope direction from each angle to the next (consecutive samples of a fine grid).
  void spans(const double* theta_rad, const double* cos_psi2, const double* sin_psi2,
             std::size_t count, RopeDirection* dir, RopeSpan* out) const;

 private:
  template <class Out, class Line>
  const char* solve(double theta_rad, double c, double s, RopeDirection* dir, const Line* direct,
                    Out& out) const;

  PulleyGeometry g_;
  Vec2 pulley3_, pulley4_;
  Vec2 from_bar_p1_, from_bar_p2_;  ///< bar -> pulley 3 tangent points
  double from_bar_length_ = 0.0;
  bool from_bar_ok_ = false;
  Vec2 bar_local_p1_, bar_local_p2_, bar_local_w_;  ///< pulley 2 -> bar tangent, pulley-2 frame
  double to_bar_length_ = 0.0;
  bool to_bar_ok_ = false;
  Vec2 leave3_fixed_, enter4_;
  double exit_length_ = 0.0;
  bool exit_ok_ = false;
  double bar_local_dir_ = 0.0;  ///< direction angle of the pulley 2 -> bar tangent, pulley-2 frame
  double from_bar_dir_ = 0.0;   ///< direction angle of the bar -> pulley 3 tangent
  double leave3_angle_ = 0.0;   ///< polar angle of leave3 about pulley 3
  bool from_bar_hits_pulley4_ = false;
  Vec2 exit_dir_;                           ///< unit direction of the pulley 3 -> pulley 4 segment
  double anchor_c_ = 1.0, anchor_s_ = 0.0;  ///< rotation from pulley 2's radius to A'
};

/// The rope path at shoulder flexion `theta_rad`. Never NaN: an impossible path (pulleys that
/// touch, a rope crossing a pulley or the bar, a rope unwound past its anchor) is returned
/// with invalid_reason set.
RopeState calcRopeState(const PulleyGeometry& g, double theta_rad);

/// Polar angle (rad) of pulley 2's centre about O at flexion theta: theta - alpha + 3 deg
/// (D-TORQUE-B-1).
double calcPulley2Angle(const PulleyGeometry& g, double theta_rad);

}  // namespace exo::torque
