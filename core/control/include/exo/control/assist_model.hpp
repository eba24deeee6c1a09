#pragma once
// The mechanism side of the controller preview, behind one small interface.
//
// The controller moves a ball-screw nut; everything the mechanism does with that travel (how
// the PATA follows the rod setting beta, how far the nut must push the rod, how much the spring
// group pulls on the nut, what torque reaches the arm, where the levels and free mode put the
// nut) is asked of an AssistModel. The implementation is MotorisedAssistModel
// (motorised_assist_model.hpp), core/torque's motorised generator; tests add small fakes
// (docs/decisions.md D-CONTROL-1).
//
// Conventions: nut travel x_n (m) along the spindle, positive when the nut pulls the wire (more
// spring extension; seed 002 eq. 2 makes the rod-push positions negative); beta (rad) the
// moving pulley's rail angle, -30 deg (rod at rest) to +30 deg; theta (rad) shoulder flexion
// (SPEC 2). Forces in N, torques in N m, positive torque lifts the arm.
//
// Free mode is not a flag: the controller parks the nut where the wire is slack at every arm
// angle, and a slack wire (spring force 0) gives zero torque. Every implementation keeps that
// rule (tests/control/test_motorised_assist_model.cpp checks it).

#include <array>
#include <string>
#include <utility>

namespace exo::control {

/// Where the mechanism is: nut travel (m), rod setting beta (rad), shoulder angle theta (rad).
struct AssistState {
  double nut_travel_m = 0.0;
  double beta_rad = 0.0;
  double theta_rad = 0.0;
};

/// Nut travels of the modes for one rod setting, from the mechanism model.
struct ModeTravels {
  double slack_limit_m = 0.0;       ///< the wire is slack at every arm angle at or below this (m)
  std::array<double, 3> level_m{};  ///< levels 1, 2, 3 (m)
  std::array<double, 3> peak_torque_Nm{};  ///< peak of each level's torque curve (N m)
  double pata_rad = 0.0;                   ///< angle of level 1's peak (rad)
};

class AssistModel {
 public:
  virtual ~AssistModel() = default;
  /// Machine name, e.g. "motorised".
  virtual std::string id() const = 0;
  /// Human name with its source.
  virtual std::string title() const = 0;
  /// Rail limits of beta (rad): {min, max}.
  virtual std::pair<double, double> betaRange() const = 0;
  /// Low-level torque tau_d the levels are built for (N m).
  virtual double targetTorque() const = 0;
  /// The peak assistive torque angle (rad) of level 1 at rod setting beta (rad).
  virtual double calcPata(double beta_rad) const = 0;
  /// The rod setting beta (rad) for a requested PATA (rad), clamped to betaRange().
  virtual double calcBetaForPata(double pata_rad) const = 0;
  /// Nut travel (m) at which the nut has pushed the rod to beta (seed 002 eq. 1-2).
  virtual double calcRodNutTravel(double beta_rad) const = 0;
  /// Slack limit, level travels and peaks at rod setting beta (rad).
  virtual ModeTravels calcModeTravels(double beta_rad) const = 0;
  /// Tension of the spring group pulling on the nut (N), >= 0 (a slack wire carries nothing).
  virtual double calcSpringForce(const AssistState& s) const = 0;
  /// Assist torque at the shoulder (N m); 0 whenever calcSpringForce(s) is 0.
  virtual double calcAssistTorque(const AssistState& s) const = 0;
  /// Energy stored in the spring group (J).
  virtual double calcSpringEnergy(const AssistState& s) const = 0;
};

}  // namespace exo::control
