#pragma once
// Pulley/wire torque generator with adjustable PATA (HIT-POSE, Tian et al. 2025, seed 001;
// SPEC 4.2). The rope geometry is in pulley_geometry.hpp; the spring model and the curve are
// explained at the top of pulley.cpp.

#include <optional>
#include <string>
#include <vector>

#include "exo/common/units.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/pulley_geometry.hpp"

namespace exo::torque {

/// Safety limit of the joint (seed 001): the spring extension is referred to it (rad).
inline constexpr double kPulleyThetaMax = degToRad(170.0);

/// Parameter order of PulleyMechanism (index into ParamValues).
namespace pulley_param {
enum : std::size_t {
  kK = 0,   ///< "k": spring group stiffness K (N/m)
  kLi,      ///< "li": initial extension L_i at theta_max (m)
  kR1,      ///< "r1": O to pulley 2 (m)
  kR2,      ///< "r2": O to guide rail (m)
  kR3,      ///< "r3": joint bar radius (m)
  kAlpha,   ///< "alpha": mounting-hole angle of pulley 2 (rad)
  kBeta,    ///< "beta": angle of pulley 3 (rad)
  kRadius,  ///< "r_pulley": pulley radius (m)
  kTravel,  ///< "travel_max": largest extension of the spring group (m)
  kCount
};
}  // namespace pulley_param

/// HIT-POSE's generator: tau = F_s L_exo, F_s = K dL,
/// dL(theta) = L_A'B'(theta) - L_A'B'(170 deg) + L_i.
class PulleyMechanism final : public Mechanism {
 public:
  std::string id() const override { return "pulley"; }
  std::string title() const override;
  const std::vector<ParamMeta>& params() const override;
  std::string findParamsProblem(const ParamValues& p) const override;
  Curve calcCurve(const ParamValues& p, const std::vector<double>& theta_rad) const override;
  /// The angle where the rope leaves the joint bar (phase I -> II), rad.
  std::optional<double> calcCriticalAngle(const ParamValues& p) const override;
};

/// The circle layout of a PulleyMechanism parameter set.
PulleyGeometry pulleyGeometryOf(const ParamValues& p);

/// Spring model shared by the passive and the motorised generator: the extension is
///   dL(theta) = L_A'B'(theta) - length_ref_m + offset_m   (m),
/// F_s = K max(dL, 0) (a slack rope pulls nothing), tau = F_s L_exo, E = 1/2 K max(dL, 0)^2.
struct RopeSpring {
  double stiffness_N_per_m = 0.0;  ///< K
  double length_ref_m = 0.0;       ///< L_A'B' at the reference angle
  double offset_m = 0.0;           ///< extension at the reference angle
  double travel_max_m = 0.0;       ///< largest extension the spring group allows
};

/// Torque and energy on `theta_rad`; invalid_reason names the first failing angle in degrees.
Curve calcRopeCurve(const PulleyGeometry& g, const RopeSpring& s,
                    const std::vector<double>& theta_rad);

/// First angle of [0, theta_end] at which the rope leaves the bar, found by a 0.5 deg scan and
/// bisection to 1e-10 rad; empty when the rope is never on the bar or never leaves it, or the
/// geometry fails. Rad.
std::optional<double> calcBarLeaveAngle(const PulleyGeometry& g, double theta_end_rad = kPi);

/// Where a curve peaks: the largest sample refined by a parabola through its neighbours.
struct CurvePeak {
  double torque_Nm = 0.0;
  double angle_rad = 0.0;  ///< the PATA
};
CurvePeak findCurvePeak(const Curve& c);

/// The uniform grid of n samples on [0, pi] (n >= 2), e.g. 1801 for 0.1 deg.
std::vector<double> makeUniformGrid(std::size_t n);

}  // namespace exo::torque
