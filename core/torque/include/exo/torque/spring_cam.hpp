#pragma once
// Spring-cam torque generator with Bowden cable (Ding et al. 2023, seed 000 appendix; SPEC 4.1).
// The physics and the decisions are explained at the top of src/spring_cam.cpp.
//
// Parameters (SI, ParamValues order; metadata in params()):
//   k       spring stiffness (N/m)               r0      shoulder hinge radius (m)
//   r       cam radius (m)                       dr      cam eccentricity (m)
//   r3      roller radius (m)                    h, w    roller offsets from the cam axis O_1 (m)
//   l0      extra cavity: free cable-A travel before the spring is compressed (m)
//   alpha_0 hinge angle at cam angle 0, spring relaxed, arm up (rad)

#include "exo/torque/mechanism.hpp"
#include "exo/torque/vec2.hpp"

namespace exo::torque {

/// Indices into the spring-cam ParamValues.
enum SpringCamParam : std::size_t {
  kSpringK,
  kHingeR0,
  kCamR,
  kCamDr,
  kRollerR3,
  kRollerH,
  kRollerW,
  kCavityL0,
  kAlpha0,
  kSpringCamParamCount
};

/// The cam and roller geometry (m), the part of the parameters the cable geometry depends on.
struct CamGeometry {
  double r = 0.0;   ///< cam radius (m)
  double dr = 0.0;  ///< eccentricity |O O_1| (m)
  double r3 = 0.0;  ///< roller radius (m)
  double h = 0.0;   ///< vertical roller offset from O_1 (m)
  double w = 0.0;   ///< horizontal roller offset from O_1 (m)
};

/// Cable A at cam rotation gamma (rad, counterclockwise from the initial position).
/// Cable B at gamma is cable A at pi - gamma (mirror symmetry of the rollers, eq. A-5).
struct CamCable {
  double travel_m = 0.0;  ///< x_1: cable length wound in from the cam side, up to a constant (m)
  double arm_m = 0.0;     ///< r_1: moment arm of the cable force about O_1 (m)
  double wrap_rad = 0.0;  ///< angle of cable wrapped on the cam from the fixed point A (rad)
  double free_m = 0.0;    ///< l_3: free tangent length from cam to roller (m); negative = none
  // Where the free length touches (frame of O_1: x right, y up; calcCamCableExact only, the
  // paper's formulas give no points). The mechanism drawing shows them (mechanism_drawing.hpp).
  Vec2 cam_touch;     ///< B: where cable A leaves the cam (m)
  Vec2 roller_touch;  ///< D: where it reaches the roller O_2 (m)
};

/// The energy-consistent model: exact tangent geometry by vector algebra; travel includes the
/// change of wrap on the roller, so arm_m == d travel_m / d gamma exactly (virtual work).
CamCable calcCamCableExact(const CamGeometry& g, double gamma_rad);

/// The appendix formulas taken literally: x_1 = l_3 + arc AB (no roller wrap) and
/// r_1 = l_1 sin(beta_2 +- beta_4) - r_3. free_m < 0 when the square root of A-2 is negative.
CamCable calcCamCablePaper(const CamGeometry& g, double gamma_rad);

/// The spring-cam at one shoulder angle (spring_cam_pose.cpp): the cam angle that puts the hinge
/// at theta, both cables there and the spring. What the mechanism drawing shows.
struct CamPose {
  double gamma_rad = 0.0;  ///< cam rotation from the initial position (rad)
  CamCable cable_a;        ///< cable A at gamma, exact tangent geometry (with its points)
  /// Cable A's state at pi - gamma: mirrored about the vertical through O_1 it is cable B
  /// (eq. A-5), so r_2 = cable_b.arm_m and cable B's points are cable_b's with x negated.
  CamCable cable_b;
  double arm_a_m = 0.0;        ///< r_1 as the variant computes it (m)
  double arm_b_m = 0.0;        ///< r_2 as the variant computes it (m)
  double pull_m = 0.0;         ///< x_1 - x_10: cable A drawn in since the rest position (m)
  double compression_m = 0.0;  ///< spring compression max(0, pull - l_0) (m)
  bool at_rest = false;        ///< theta >= alpha_0: the cam rests at gamma = 0, cable B slack
  std::string invalid_reason;  ///< empty when the cam reaches theta; otherwise why
  bool valid() const { return invalid_reason.empty(); }
};

/// The pose at shoulder flexion `theta_rad` for parameters `p` (a spring-cam set): gamma solves
/// alpha_0 - |x_2(gamma) - x_20| / r_0 = theta (D-TORQUE-1) by bisection to 1e-13 rad on the
/// variant's own x_2 (`paper`: the appendix formulas; the drawn points are always the exact
/// tangent geometry, docs/decisions.md D-MECHVIEW-3).
CamPose calcCamPose(const ParamValues& p, double theta_rad, bool paper = false);

class SpringCam final : public Mechanism {
 public:
  enum class Variant {
    ExactTangent,  ///< "spring_cam": default, energy-consistent
    PaperFormula,  ///< "spring_cam_paper": the appendix's r_1 and x_1, for comparison
  };
  explicit SpringCam(Variant variant) : variant_(variant) {}

  std::string id() const override;
  std::string title() const override;
  const std::vector<ParamMeta>& params() const override;
  std::string findParamsProblem(const ParamValues& p) const override;
  Curve calcCurve(const ParamValues& p, const std::vector<double>& theta_rad) const override;
  bool isEnergyConsistent() const override { return variant_ == Variant::ExactTangent; }

  Variant variant() const { return variant_; }

 private:
  Variant variant_;
};

/// The spring-cam parameter metadata (shared by both variants). Defaults are the shipped preset
/// geometry (assets/presets/spring_cam.json), fitted to the published curve.
const std::vector<ParamMeta>& springCamParams();

}  // namespace exo::torque
