#pragma once
// One interface for every torque generator (SPEC section 4).
//
// Model apart from data: a Mechanism is stateless and immutable; its parameters are a value
// (ParamValues, SI, in the order of params()) passed to every calculation. The metadata in
// params() is the single source of truth for panels, validation, CLI --set and file schemas.
//
// theta is shoulder flexion (rad, 0 = arm hanging, pi = straight up, SPEC 2); torque is positive
// when it lifts the arm (N m); energy is the spring's stored energy (J).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exo/common/param.hpp"

namespace exo::torque {

/// Parameter values in the order of Mechanism::params(), SI units.
using ParamValues = std::vector<double>;

/// A torque curve on an angle grid. When the parameter set leaves the mechanism's geometry at
/// any sample, invalid_reason says why (naming the parameter or the geometric condition and the
/// angle) and torque_Nm / energy_J are empty: an invalid set never reaches a plot as NaN.
struct Curve {
  std::vector<double> theta_rad;
  std::vector<double> torque_Nm;
  std::vector<double> energy_J;  ///< stored spring energy E(theta)
  std::string invalid_reason;
  bool valid() const { return invalid_reason.empty(); }
};

class Mechanism {
 public:
  virtual ~Mechanism() = default;
  /// Machine name used in presets, files and the CLI: "spring_cam", "pulley", "motorised".
  virtual std::string id() const = 0;
  /// Human name with its source, e.g. "Spring-cam with Bowden cable (Ding et al. 2023)".
  virtual std::string title() const = 0;
  /// Metadata of every parameter, in ParamValues order.
  virtual const std::vector<ParamMeta>& params() const = 0;
  /// Empty when `p` is a valid parameter set (every value within its metadata range and the
  /// geometry closes at every angle in [0, pi]); otherwise the reason.
  virtual std::string findParamsProblem(const ParamValues& p) const = 0;
  /// Torque and stored energy at each angle of `theta_rad` (see Curve for invalid sets).
  virtual Curve calcCurve(const ParamValues& p, const std::vector<double>& theta_rad) const = 0;
  /// The critical angle theta_c between assistance phase I (low torque) and phase II, where the
  /// mechanism has one (the pulley generators); empty otherwise. `p` must be valid.
  virtual std::optional<double> calcCriticalAngle(const ParamValues& p) const {
    (void)p;
    return std::nullopt;
  }
  /// True when energy_J is the integral of the torque (E(theta) = integral from theta to pi of
  /// tau), as for every physical model. False only for literal transcriptions kept for
  /// comparison that break virtual work (spring_cam_paper, docs/decisions.md D-TORQUE-2).
  virtual bool isEnergyConsistent() const { return true; }

  /// The defaults of params().
  ParamValues defaults() const;
  /// Index of the parameter `key`; throws InputError naming the mechanism's parameters.
  std::size_t indexOf(const std::string& key) const;
};

/// Parameter access by key, for CLI --set, presets and the fitters.

/// Empty when `p` has one finite value per parameter, each within its metadata range;
/// otherwise the checkParam message of the first offending value (naming key, value, range).
std::string findRangeProblem(const Mechanism& mech, const ParamValues& p);

/// The value (SI) of parameter `key` in `p`; InputError for an unknown key or a wrong-size `p`.
double getParam(const Mechanism& mech, const ParamValues& p, const std::string& key);

/// `p` with parameter `key` set to `value_si`, checked by checkParam (InputError naming the
/// key, the value and the range in display units).
ParamValues setParam(const Mechanism& mech, ParamValues p, const std::string& key, double value_si);

/// The mechanism with this id ("spring_cam", "pulley", "motorised"); throws InputError otherwise.
std::unique_ptr<Mechanism> makeMechanism(const std::string& id);

/// Ids of every mechanism, for help texts and menus.
std::vector<std::string> mechanismIds();

}  // namespace exo::torque
