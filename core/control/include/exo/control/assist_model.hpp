#pragma once
// The mechanism side of the controller preview, behind one small interface.
//
// The controller moves a ball-screw nut; everything the mechanism does with that travel (how
// the PATA follows the rod setting beta, how far the nut must push the rod, how much the spring
// group pulls on the nut, what torque reaches the arm) is asked of an AssistModel. The preview's
// default is SimpleAssistModel (simple_assist_model.hpp, SPEC 4.3 equations with a stated
// force-arm shape); at merge the lead swaps in core/torque's motorised generator behind this
// same interface (docs/decisions.md D-CONTROL-1).
//
// Conventions: nut travel x_n (m) along the spindle, positive when the nut pulls the wire (more
// spring extension; seed 002 eq. 2 makes the rod-push positions negative); beta (rad) the
// moving pulley's rail angle, -30 deg (rod at rest) to +30 deg; theta (rad) shoulder flexion
// (SPEC 2). Forces in N, torques in N m, positive torque lifts the arm.
//
// Free mode is not a flag: the controller parks the nut where the wire is slack, and a slack
// wire (spring force 0) must give zero torque at every arm angle. Every implementation keeps
// that rule (tests/control/test_assist_model.cpp checks it for the default).

#include <string>
#include <vector>

#include "exo/common/param.hpp"

namespace exo::control {

/// Where the mechanism is: nut travel (m), rod setting beta (rad), shoulder angle theta (rad).
struct AssistState {
  double nut_travel_m = 0.0;
  double beta_rad = 0.0;
  double theta_rad = 0.0;
};

class AssistModel {
 public:
  virtual ~AssistModel() = default;
  /// Machine name, e.g. "spec43_simple".
  virtual std::string id() const = 0;
  /// Human name with its source.
  virtual std::string title() const = 0;
  /// Rail limits of beta (rad): {min, max}.
  virtual std::pair<double, double> betaRange() const = 0;
  /// The peak assistive torque angle (rad) produced by rod setting beta (rad).
  virtual double calcPata(double beta_rad) const = 0;
  /// The rod setting beta (rad) for a requested PATA (rad), clamped to betaRange().
  virtual double calcBetaForPata(double pata_rad) const = 0;
  /// Nut travel (m) at which the nut has pushed the rod to beta (seed 002 eq. 1-2).
  virtual double calcRodNutTravel(double beta_rad) const = 0;
  /// Tension of the spring group pulling on the nut (N), >= 0 (a slack wire carries nothing).
  virtual double calcSpringForce(const AssistState& s) const = 0;
  /// Assist torque at the shoulder (N m); 0 whenever calcSpringForce(s) is 0.
  virtual double calcAssistTorque(const AssistState& s) const = 0;
};

/// Nut travel (m) at which the wire just becomes taut for rod setting beta: the largest travel
/// with zero spring force, found by bisection over [lo_m, hi_m] (InputError when the force is
/// not zero at lo_m or not positive at hi_m).
double findSlackLimit(const AssistModel& m, double beta_rad, double lo_m, double hi_m);

/// Nut travel (m) that gives `torque_Nm` at the PATA of rod setting beta, by bisection over
/// [lo_m, hi_m] on the model's torque (which must rise with travel there). InputError naming
/// the torque and the reachable range when the torque cannot be reached inside the range.
double findTravelForPeakTorque(const AssistModel& m, double beta_rad, double torque_Nm,
                               double lo_m, double hi_m);

}  // namespace exo::control
