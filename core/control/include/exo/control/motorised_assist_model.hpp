#pragma once
// The controller preview's mechanism: core/torque's motorised HIT-SASE generator (seed 002,
// SPEC 4.3; core/torque/include/exo/torque/motorised.hpp) behind AssistModel. Nothing about
// the mechanism is copied here: K, l_0, r_2, delta, the rope geometry, the free-mode slack
// rule and the level nut positions all come from the torque model's parameter set (normally
// assets/presets/motorised_hit_sase.json) and its `calcLevelTable`; the explanation of the
// adapter is at the top of motorised_assist_model.cpp (docs/decisions.md D-CONTROL-1).

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"
#include "exo/control/assist_model.hpp"
#include "exo/torque/motorised.hpp"

namespace exo::control {

/// Name of the preset the preview uses by default.
inline constexpr const char* kDefaultMotorisedPreset = "motorised_hit_sase";

class MotorisedAssistModel final : public AssistModel {
 public:
  /// `base`: a MotorisedMechanism parameter set (SI, in its params() order). Its tau_low is
  /// replaced by 0.5 tau_load(90 deg) of `wearer` under `target` (seed 002 eq. 7; with the
  /// tool when chosen and the device's parts, D-PART-8); beta and level are set by the
  /// controller. InputError when the set is invalid for this wearer at beta = -30 deg.
  MotorisedAssistModel(const torque::ParamValues& base, const Wearer& wearer,
                       const AssistTarget& target = {});

  std::string id() const override { return "motorised"; }
  std::string title() const override;
  std::pair<double, double> betaRange() const override;
  double targetTorque() const override;
  double calcPata(double beta_rad) const override;
  /// By core/torque's solveBetaForPata (PATA within 0.01 deg of the request), clamped to the rail.
  double calcBetaForPata(double pata_rad) const override;
  double calcRodNutTravel(double beta_rad) const override;
  ModeTravels calcModeTravels(double beta_rad) const override;
  double calcSpringForce(const AssistState& s) const override;
  double calcAssistTorque(const AssistState& s) const override;
  double calcSpringEnergy(const AssistState& s) const override;

  /// The torque model's parameter set (tau_low = this wearer's) with `beta_rad` and `level`.
  torque::ParamValues paramsAt(double beta_rad, int level) const;
  /// core/torque's level table for this wearer at beta (computed once per beta, cached).
  torque::MotorisedLevels levelTable(double beta_rad) const;
  const Wearer& wearer() const { return wearer_; }

 private:
  struct Setting;
  std::shared_ptr<const Setting> settingFor(double beta_rad) const;
  /// Spring extension (m) and force arm L_exo (m) at state s.
  std::pair<double, double> calcExtension(const AssistState& s) const;

  torque::MotorisedMechanism mech_;
  torque::ParamValues p_;
  Wearer wearer_;
  AssistTarget target_;
  mutable std::mutex mutex_;
  mutable std::vector<std::shared_ptr<const Setting>> cache_;  ///< most recent first
};

/// The preview's default mechanism: preset kDefaultMotorisedPreset found in `search_dirs`
/// (exo::defaultAssetSearchPath() in programs), for `wearer`.
std::unique_ptr<MotorisedAssistModel> makeDefaultAssistModel(
    const Wearer& wearer, const std::vector<std::string>& search_dirs,
    const AssistTarget& target = {});

}  // namespace exo::control
