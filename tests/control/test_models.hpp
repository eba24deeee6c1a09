#pragma once
// Mechanism stand-ins for tests of the drive and the loop.
#include "exo/control/assist_model.hpp"

namespace exo::control::fakes {

/// A spring of constant force on the nut (N) and no torque, to isolate the drive.
class ConstantForce final : public AssistModel {
 public:
  explicit ConstantForce(double f) : f_(f) {}
  std::string id() const override { return "constant"; }
  std::string title() const override { return "constant force"; }
  std::pair<double, double> betaRange() const override { return {-0.5, 0.5}; }
  double calcPata(double b) const override { return 2.0 - b; }
  double calcBetaForPata(double p) const override { return 2.0 - p; }
  double calcRodNutTravel(double) const override { return 0.0; }
  double calcSpringForce(const AssistState&) const override { return f_; }
  double calcAssistTorque(const AssistState&) const override { return 0.0; }

 private:
  double f_;
};

}  // namespace exo::control::fakes
