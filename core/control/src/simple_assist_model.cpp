// Default mechanism of the controller preview (SPEC 4.3); see the header for the equations and
// the zero-torque rules. Replaced at merge by core/torque's motorised model (D-CONTROL-1).
#include "exo/control/simple_assist_model.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/units.hpp"
#include "exo/control/param_fields.hpp"

namespace exo::control {
namespace {

const std::vector<ParamField<SimpleAssistParams>>& fields() {
  using P = SimpleAssistParams;
  static const std::vector<ParamField<P>> f = {
      {{"stiffness_N_per_m", "Spring group stiffness", "K", units::newtonPerMm(), 12000.0, 1000.0,
        50000.0, 500.0, 1, "Parallel spring group (seed 002: 12 N/mm)"},
       &P::stiffness_N_per_m},
      {{"pretension_m", "Spring pretension travel", "l_0", units::millimetre(), 5e-3, 0.0, 30e-3,
        0.5e-3, 1, "Keeps the wire from loosening (seed 002: 5 mm)"},
       &P::pretension_m},
      {{"rail_distance_m", "Rail distance", "r_2", units::millimetre(), 40e-3, 10e-3, 100e-3,
        1e-3, 1, "Guide rail to the sagittal F/E joint (seed 001 default: 40 mm)"},
       &P::rail_distance_m},
      {{"pulley_radius_m", "Pulley radius R_2 = R_3", "R_2", units::millimetre(), 7e-3, 2e-3,
        20e-3, 0.5e-3, 1, "Moving and direction pulleys (seed 002: 7 mm)"},
       &P::pulley_radius_m},
      {{"base_angle_rad", "Parallelogram base angle", "delta", units::degree(), degToRad(45.0),
        degToRad(15.0), degToRad(75.0), degToRad(1.0), 1,
        "Rod parallelogram (seed 002 eq. 2; value not published: assumption 45 deg)"},
       &P::base_angle_rad},
      {{"force_arm_m", "Force arm at the PATA", "r", units::millimetre(), 20e-3, 5e-3, 60e-3,
        0.5e-3, 1,
        "Wire's moment arm at the PATA (seed 002 eq. 9; not published: assumption 20 mm = r_1 of "
        "seed 001)"},
       &P::force_arm_m},
      {{"pata_offset_rad", "PATA at beta = 0", "theta_0 + alpha", units::degree(),
        degToRad(120.0), degToRad(60.0), degToRad(170.0), degToRad(1.0), 1,
        "SPEC 4.2: theta_0 = 80 deg plus alpha = 40 deg"},
       &P::pata_offset_rad},
      {{"pata_slope", "PATA per beta", "k", units::dimensionless(), 1.0, 0.2, 3.0, 0.05, 2,
        "SPEC 4.2: PATA = theta_0 + alpha - k beta, k ~ 1"},
       &P::pata_slope},
  };
  return f;
}

constexpr double kBetaLimit = degToRad(30.0);  // SPEC 4.3: beta in [-30, 30] deg

}  // namespace

const std::vector<ParamMeta>& simpleAssistParams() {
  static const std::vector<ParamMeta> m = metasOf(fields());
  return m;
}

bool setSimpleAssistParam(SimpleAssistParams& p, const std::string& key, double value_si) {
  return setField(fields(), p, key, value_si);
}

std::vector<double> simpleAssistParamValues(const SimpleAssistParams& p) { return valuesOf(fields(), p); }

SimpleAssistModel::SimpleAssistModel(const SimpleAssistParams& p) : p_(p) {
  checkFields(fields(), p_);
}

std::string SimpleAssistModel::title() const {
  return "SPEC 4.3 motorised generator, eq. 1-4 and 9, cosine force arm (preview default)";
}

std::pair<double, double> SimpleAssistModel::betaRange() const { return {-kBetaLimit, kBetaLimit}; }

double SimpleAssistModel::calcPata(double beta_rad) const {
  return p_.pata_offset_rad - p_.pata_slope * beta_rad;
}

double SimpleAssistModel::calcBetaForPata(double pata_rad) const {
  return std::clamp((p_.pata_offset_rad - pata_rad) / p_.pata_slope, -kBetaLimit, kBetaLimit);
}

double SimpleAssistModel::calcRodNutTravel(double beta_rad) const {
  const double d = p_.rail_distance_m * (std::tan(kBetaLimit) + std::tan(beta_rad));
  return -d / std::tan(p_.base_angle_rad);
}

double SimpleAssistModel::calcTangentChange(double beta_rad) const {
  const double d = p_.rail_distance_m * (std::tan(kBetaLimit) + std::tan(beta_rad));
  const double rr = 2.0 * p_.pulley_radius_m;  // R_2 + R_3
  const double dc = d + rr;
  return std::sqrt(std::max(0.0, dc * dc - rr * rr));
}

namespace {
double extension(const SimpleAssistParams& p, double lp, const AssistState& s) {
  return std::max(0.0, s.nut_travel_m + p.pretension_m + lp);
}
}  // namespace

double SimpleAssistModel::calcSpringForce(const AssistState& s) const {
  return p_.stiffness_N_per_m * extension(p_, calcTangentChange(s.beta_rad), s);
}

double SimpleAssistModel::calcSpringEnergy(const AssistState& s) const {
  const double e = extension(p_, calcTangentChange(s.beta_rad), s);
  return 0.5 * p_.stiffness_N_per_m * e * e;
}

// Cosine force arm around the PATA, r = 20 mm by default (D-CONTROL-3).
double SimpleAssistModel::calcAssistTorque(const AssistState& s) const {
  const double shape = std::max(0.0, std::cos(s.theta_rad - calcPata(s.beta_rad)));
  return calcSpringForce(s) * p_.force_arm_m * shape;
}

std::unique_ptr<AssistModel> makeDefaultAssistModel() {
  return std::make_unique<SimpleAssistModel>();
}

}  // namespace exo::control
