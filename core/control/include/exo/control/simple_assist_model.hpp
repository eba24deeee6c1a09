#pragma once
// Default mechanism for the controller preview: SPEC 4.3's equations of the motorised
// generator, with a simple stated shape of the force arm. The lead replaces this file pair
// (simple_assist_model.hpp/.cpp) with core/torque's motorised model at merge
// (docs/decisions.md D-CONTROL-1); nothing else in core/control names this class
// except makeDefaultAssistModel().
//
//   d   = r_2 (tan 30 deg + tan beta)                 pulley travel on the rail (eq. 1)
//   x_rod = -d / tan delta                            nut travel that pushes the rod there (eq. 2)
//   l_p = sqrt(d_c^2 - (R_2 + R_3)^2), d_c = d + R_2 + R_3        (eq. 3-4)
//   F_s = K max(0, x_n + l_0 + l_p)                   spring force (eq. 9); 0 = slack wire
//   PATA = theta_0 + alpha - k beta                   (SPEC 4.2: theta_0 = 80 deg, alpha = 40 deg, k = 1)
//   tau(theta) = F_s r max(0, cos(theta - PATA))      (assumption: the force arm is r at the
//                                                       PATA and falls as a cosine, so the
//                                                       torque is zero 90 deg or more from it)
//
// Zero-torque rules: (1) slack wire, F_s = 0 (free mode parks the nut there); (2) arm angle
// 90 deg or more away from the PATA. The spring force depends on the nut and beta only, not on
// the arm angle: the arm does no work on the spring in this model (D-CONTROL-2).

#include <memory>
#include <vector>

#include "exo/control/assist_model.hpp"

namespace exo::control {

/// Parameters of the default model, SI.
struct SimpleAssistParams {
  double stiffness_N_per_m = 12000.0;   ///< K, parallel spring group (seed 002: 12 N/mm)
  double pretension_m = 5e-3;           ///< l_0 (seed 002: 5 mm)
  double rail_distance_m = 40e-3;       ///< r_2 (seed 001 default: 40 mm)
  double pulley_radius_m = 7e-3;        ///< R_2 = R_3 (seed 002: 7 mm)
  double base_angle_rad = 0.7853981633974483;  ///< delta, parallelogram base angle (assumption 45 deg)
  double force_arm_m = 20e-3;           ///< r at the PATA (assumption 20 mm, D-CONTROL-3)
  double pata_offset_rad = 2.0943951023931957;  ///< theta_0 + alpha (SPEC 4.2: 80 + 40 = 120 deg)
  double pata_slope = 1.0;              ///< k in PATA = theta_0 + alpha - k beta (SPEC 4.2: ~1)
};

/// Metadata of SimpleAssistParams, in field order: "stiffness_N_per_m", "pretension_m",
/// "rail_distance_m", "pulley_radius_m", "base_angle_rad", "force_arm_m", "pata_offset_rad",
/// "pata_slope".
const std::vector<ParamMeta>& simpleAssistParams();

/// Sets field `key` of `p` after checking it against its metadata (InputError); false when no
/// field has that key.
bool setSimpleAssistParam(SimpleAssistParams& p, const std::string& key, double value_si);
/// The values of every field, in simpleAssistParams() order.
std::vector<double> simpleAssistParamValues(const SimpleAssistParams& p);

class SimpleAssistModel final : public AssistModel {
 public:
  /// Checks every field against its metadata (InputError naming the field).
  explicit SimpleAssistModel(const SimpleAssistParams& p = {});
  const SimpleAssistParams& params() const { return p_; }
  std::string id() const override { return "spec43_simple"; }
  std::string title() const override;
  std::pair<double, double> betaRange() const override;
  double calcPata(double beta_rad) const override;
  double calcBetaForPata(double pata_rad) const override;
  double calcRodNutTravel(double beta_rad) const override;
  double calcSpringForce(const AssistState& s) const override;
  double calcAssistTorque(const AssistState& s) const override;
  /// l_p (m) for rod setting beta (eq. 3-4).
  double calcTangentChange(double beta_rad) const;
  /// Stored spring energy (J): K/2 max(0, x_n + l_0 + l_p)^2.
  double calcSpringEnergy(const AssistState& s) const;

 private:
  SimpleAssistParams p_;
};

/// The preview's default mechanism (SimpleAssistModel with default parameters).
std::unique_ptr<AssistModel> makeDefaultAssistModel();

}  // namespace exo::control
