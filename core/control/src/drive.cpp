// Drive model: see drive.hpp for the equations and docs/decisions.md D-CONTROL-4..7.
#include "exo/control/drive.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/units.hpp"
#include "exo/control/param_fields.hpp"
#include "exo/torque/motorised.hpp"

namespace exo::control {
namespace {

DisplayUnit unit(const char* si, const char* sym, double scale) {
  return {si, sym, scale};
}

// Constants and their sources: docs/decisions.md D-CONTROL-4.
const std::vector<ParamField<DriveParams>>& fields() {
  using P = DriveParams;
  static const std::vector<ParamField<P>> f = {
      {{"bus_voltage_V", "Supply voltage", "V_bus", unit("V", "V", 1), 24, 6, 48, 0.5, 1,
        "Battery and driver supply (HIT-SASE: 24 V pack)"},
       &P::bus_voltage_V},
      {{"max_duty", "Usable supply fraction", "d_max", units::percent(), 0.9, 0.5, 1.0, 0.01, 0,
        "Largest winding voltage / supply the driver's PWM gives (assumption)"},
       &P::max_duty},
      {{"max_current_A", "Current limit", "i_max", unit("A", "A", 1), 1.5, 0.05, 10, 0.05, 2,
        "Driver continuous current (HIT-SASE: EPOS4 Compact 24/1.5, 1.5 A)"},
       &P::max_current_A},
      {{"resistance_ohm", "Terminal resistance", "R", unit("ohm", "ohm", 1), 29.4, 0.5, 200, 0.1, 1,
        "EC-max 16 8 W, 24 V winding (datasheet, from memory)"},
       &P::resistance_ohm},
      {{"torque_constant_Nm_per_A", "Torque constant", "k_t", unit("N m/A", "mN m/A", 1e3), 0.0206,
        0.002, 0.2, 0.0001, 2, "EC-max 16 8 W, 24 V winding; k_e = k_t (datasheet, from memory)"},
       &P::torque_constant_Nm_per_A},
      {{"rotor_inertia_kgm2", "Rotor inertia", "J_m", unit("kg m^2", "g cm^2", 1e7), 1.03e-7, 1e-9,
        1e-5, 1e-9, 3, "EC-max 16 rotor (datasheet, from memory: 1.03 g cm^2)"},
       &P::rotor_inertia_kgm2},
      {{"gear_inertia_kgm2", "Gearhead inertia", "J_g", unit("kg m^2", "g cm^2", 1e7), 0.05e-7, 0,
        1e-5, 1e-9, 3, "GP 22 at its input (assumption)"},
       &P::gear_inertia_kgm2},
      {{"motor_friction_Nm", "Motor Coulomb friction", "c_m", unit("N m", "mN m", 1e3), 0.24e-3, 0,
        5e-3, 1e-5, 3,
        "Half the no-load torque k_t I_0, I_0 ~ 23 mA (datasheet from memory, split "
        "assumed)"},
       &P::motor_friction_Nm},
      {{"motor_viscous_Nms", "Motor viscous friction", "b_m", unit("N m s", "uN m s", 1e6), 2.1e-7,
        0, 1e-5, 1e-8, 3, "Other half of the no-load torque at ~11 000 rpm (same)"},
       &P::motor_viscous_Nms},
      {{"friction_smoothing_rad_s", "Friction sign smoothing", "omega_e", unit("rad/s", "rad/s", 1),
        0.5, 0.01, 50, 0.01, 2,
        "Speed below which friction fades linearly, tanh(w/omega_e) (assumption)"},
       &P::friction_smoothing_rad_s},
      {{"gear_efficiency", "Gearhead efficiency", "eta_g", units::percent(), 0.65, 0.2, 1.0, 0.01,
        0, "GP 22, 4 stages at 90 % each (datasheet, from memory)"},
       &P::gear_efficiency},
      {{"screw_efficiency", "Ball-screw efficiency", "eta_s", units::percent(), 0.9, 0.2, 1.0, 0.01,
        0, "Typical ball screw (assumption)"},
       &P::screw_efficiency},
      {{"wire_efficiency", "Nut-to-spring efficiency", "eta_w", units::percent(), 0.81, 0.2, 1.0,
        0.01, 0, "Measured from screw to spring group (HIT-SASE: 81 +- 4 %)"},
       &P::wire_efficiency},
      {{"transmission_friction_Nm", "Unloaded transmission friction", "c_t",
        unit("N m", "mN m", 1e3), 0.05e-3, 0, 5e-3, 1e-5, 3,
        "Gear and nut drag at the motor without load (assumption)"},
       &P::transmission_friction_Nm},
      {{"driver_efficiency", "Driver efficiency", "eta_d", units::percent(), 0.92, 0.5, 1.0, 0.01,
        0, "Battery to winding (assumption)"},
       &P::driver_efficiency},
      {{"standby_power_W", "Standby power", "P_0", unit("W", "W", 1), 0.0, 0, 20, 0.1, 2,
        "Driver draw at rest; 0 counts motor power only, as HIT-SASE does"},
       &P::standby_power_W},
      {{"battery_energy_J", "Battery energy", "E_bat", unit("J", "Wh", 1.0 / 3600.0), 81.6 * 3600.0,
        3600.0, 3600.0 * 1000.0, 360.0, 1, "Pack capacity (HIT-SASE: 81.6 Wh)"},
       &P::battery_energy_J},
      {{"motors", "Motors on the pack", "n", units::dimensionless(), 2, 1, 8, 1, 0,
        "Motors sharing the pack (HIT-SASE: two)"},
       &P::motors},
  };
  return f;
}

// Smoothed sign of a speed (D-CONTROL-6).
double smoothSign(double omega, double scale) {
  return std::tanh(omega / scale);
}

struct Rates {
  double omega_dot;
  double p_bat, p_el, p_cu, p_mf, p_tf, p_wire;
};

Rates calcRates(const PlantContext& c, double theta, double omega, double i) {
  const DriveParams& p = *c.drive;
  const double kx = calcNutPerMotorRad();
  const double force = c.mechanism->calcSpringForce({kx * theta, c.beta_rad, c.theta_arm_rad});
  const double sg = smoothSign(omega, p.friction_smoothing_rad_s);
  const double load = kx * force;
  const double eta = calcTransmissionEfficiency(p);
  const double tau_m = (p.motor_friction_Nm + p.motor_viscous_Nms * std::abs(omega)) * sg;
  const double tau_t = (p.transmission_friction_Nm + (1.0 / eta - 1.0) * load) * sg;  // D-CONTROL-6
  const double kt = p.torque_constant_Nm_per_A;
  Rates r{};
  r.omega_dot = (kt * i - load - tau_m - tau_t) / calcShaftInertia(p);
  r.p_cu = p.resistance_ohm * i * i;
  r.p_el = r.p_cu + kt * omega * i;
  r.p_bat = std::max(r.p_el, 0.0) / p.driver_efficiency + p.standby_power_W;  // D-CONTROL-7
  r.p_mf = tau_m * omega;
  r.p_tf = tau_t * omega;
  r.p_wire = load * omega;  // F_s dx_n/dt
  return r;
}

}  // namespace

const std::vector<ParamMeta>& driveParams() {
  static const std::vector<ParamMeta> m = metasOf(fields());
  return m;
}

void checkDriveParams(const DriveParams& p) {
  checkFields(fields(), p);
}

bool setDriveParam(DriveParams& p, const std::string& key, double value_si) {
  return setField(fields(), p, key, value_si);
}

std::vector<double> driveParamValues(const DriveParams& p) {
  return valuesOf(fields(), p);
}

// One source of truth for the transmission: core/torque's constants (D-CONTROL-4).
double calcNutPerMotorRad() {
  return torque::kSpindlePitch_m / (2.0 * kPi * torque::kGearRatio);
}

double calcCountsPerMotorRad() {
  return static_cast<double>(torque::kEncoderLinesPerTurn * torque::kQuadrature) / (2.0 * kPi);
}

double calcShaftInertia(const DriveParams& p) {
  return p.rotor_inertia_kgm2 + p.gear_inertia_kgm2;
}

double calcTransmissionEfficiency(const DriveParams& p) {
  return p.gear_efficiency * p.screw_efficiency * p.wire_efficiency;
}

std::pair<double, double> calcCurrentRange(const DriveParams& p, double omega_rad_s) {
  const double v = p.max_duty * p.bus_voltage_V;
  const double emf = p.torque_constant_Nm_per_A * omega_rad_s;
  // Ideal current loop within the driver and voltage limits: D-CONTROL-5.
  const double lo = std::max(-p.max_current_A, (-v - emf) / p.resistance_ohm);
  const double hi = std::min(p.max_current_A, (v - emf) / p.resistance_ohm);
  return {std::min(lo, hi), hi};  // lo > hi only beyond the no-load speed: then both are hi
}

void stepDrive(const PlantContext& c, double i, double dt, DriveState& s, EnergyLedger& e) {
  // State y = (theta, omega, E_bat, E_el, E_cu, E_mf, E_tf, W_wire): classical RK4.
  const double th = s.theta_rad, om = s.omega_rad_s;
  const Rates k1 = calcRates(c, th, om, i);
  const Rates k2 = calcRates(c, th + 0.5 * dt * om, om + 0.5 * dt * k1.omega_dot, i);
  const double om2 = om + 0.5 * dt * k1.omega_dot;
  const Rates k3 = calcRates(c, th + 0.5 * dt * om2, om + 0.5 * dt * k2.omega_dot, i);
  const double om3 = om + 0.5 * dt * k2.omega_dot;
  const Rates k4 = calcRates(c, th + dt * om3, om + dt * k3.omega_dot, i);
  const double om4 = om + dt * k3.omega_dot;
  auto avg = [&](double a, double b, double cc, double d) {
    return dt / 6.0 * (a + 2 * b + 2 * cc + d);
  };
  s.theta_rad = th + avg(om, om2, om3, om4);
  s.omega_rad_s = om + avg(k1.omega_dot, k2.omega_dot, k3.omega_dot, k4.omega_dot);
  const double bat = avg(k1.p_bat, k2.p_bat, k3.p_bat, k4.p_bat);
  const double el = avg(k1.p_el, k2.p_el, k3.p_el, k4.p_el);
  e.battery_J += bat;
  e.electrical_J += el;
  e.driver_J += bat - el;
  e.copper_J += avg(k1.p_cu, k2.p_cu, k3.p_cu, k4.p_cu);
  e.motor_friction_J += avg(k1.p_mf, k2.p_mf, k3.p_mf, k4.p_mf);
  e.transmission_J += avg(k1.p_tf, k2.p_tf, k3.p_tf, k4.p_tf);
  e.wire_work_J += avg(k1.p_wire, k2.p_wire, k3.p_wire, k4.p_wire);
}

DrivePowers calcDrivePowers(const DriveParams& p, const DriveState& s, double i) {
  DrivePowers out;
  out.voltage_V = p.resistance_ohm * i + p.torque_constant_Nm_per_A * s.omega_rad_s;
  out.electrical_W = out.voltage_V * i;
  out.battery_W = std::max(out.electrical_W, 0.0) / p.driver_efficiency + p.standby_power_W;
  return out;
}

}  // namespace exo::control
