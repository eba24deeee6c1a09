#pragma once
// The drive that moves the nut: battery, motor driver, Maxon EC-max 16 (8 W), GP 22 S gearhead
// (333:1) and ball screw (1 mm pitch), 1024-count encoder (seed 002). The transmission that
// ties the motor to the nut (pitch, gear ratio, encoder counts) is core/torque's
// (exo/torque/motorised.hpp), the one source of truth the level table is built on. Every other
// constant is a field of DriveParams with metadata (driveParams()), its source stated in the
// description:
// "seed 002" (the paper), "datasheet, from memory" (maxon catalogue figures recalled, not
// re-checked: confirm before relying on them) or "assumption".
//
// Physics (motor shaft frame, SI). Motor angle theta (rad), speed omega (rad/s), nut travel
// x_n = k_x theta with k_x = p / (2 pi N). The current loop of the driver is ideal within its
// limits (electrical time constant L/R ~ 0.04 ms << the 0.4 ms position period: D-CONTROL-5), so
// the winding current i is the demanded current clamped to the current limit and to what the
// voltage allows, |R i + k_e omega| <= d_max V_bus. Then
//
//   J omega' = k_t i - k_x F_s - tau_motor(omega) - tau_trans(omega, F_s)
//   tau_motor = (c_m + b_m |omega|) sgn_e(omega)                       motor friction
//   tau_trans = (c_t + (1/eta - 1) k_x F_s) sgn_e(omega)                gear, screw, wire losses
//
// with eta = eta_gear eta_screw eta_wire and sgn_e(w) = tanh(w / omega_e) a smoothed sign
// (D-CONTROL-6). Power: at the terminals P_el = (R i + k_e omega) i = R i^2 + k_t i omega
// (k_e = k_t in SI); from the battery P_bat = max(P_el, 0) / eta_driver + P_standby (no
// regeneration, D-CONTROL-7). Every term is integrated in an EnergyLedger so the balance
//   E_battery = E_copper + E_motor_friction + E_transmission + E_driver + dKE + W_wire
// can be checked (W_wire = integral of F_s dx_n, the work the nut does on the wire).

#include <string>
#include <vector>

#include "exo/common/param.hpp"
#include "exo/control/assist_model.hpp"

namespace exo::control {

struct DriveParams {
  double bus_voltage_V = 24.0;   ///< battery / driver supply (seed 002: 24 V)
  double max_duty = 0.9;         ///< usable fraction of the supply at the winding (assumption)
  double max_current_A = 1.5;    ///< driver current limit (seed 002: EPOS4 Compact 24/1.5)
  double resistance_ohm = 29.4;  ///< terminal resistance (datasheet, from memory)
  double torque_constant_Nm_per_A = 0.0206;  ///< k_t = k_e (datasheet, from memory)
  double rotor_inertia_kgm2 = 1.03e-7;       ///< motor rotor (datasheet, from memory: 1.03 g cm^2)
  double gear_inertia_kgm2 = 0.05e-7;        ///< gearhead at its input (assumption)
  double motor_friction_Nm = 0.24e-3;  ///< c_m, half the no-load torque (from memory + assumption)
  double motor_viscous_Nms = 2.1e-7;   ///< b_m, the other half at no-load speed (same)
  double friction_smoothing_rad_s = 0.5;  ///< omega_e of the smoothed sign (assumption)
  double gear_efficiency = 0.65;          ///< 4 stages at 0.9 each (datasheet, from memory)
  double screw_efficiency = 0.9;          ///< ball screw (assumption)
  double wire_efficiency = 0.81;          ///< nut to spring group (seed 002: 81 +- 4 %)
  double transmission_friction_Nm =
      0.05e-3;  ///< c_t, unloaded gear and nut friction at the motor (assumption)
  double driver_efficiency = 0.92;  ///< battery to winding (assumption)
  double standby_power_W = 0.0;     ///< driver logic draw; 0 = motor power only, as seed 002 counts
  double battery_energy_J = 81.6 * 3600.0;  ///< pack energy (seed 002: 81.6 Wh)
  double motors = 2.0;                      ///< motors on the pack (seed 002: two)
};

/// Metadata of every DriveParams field, in declaration order (keys = field names).
const std::vector<ParamMeta>& driveParams();
/// Checks every field (InputError naming the first bad one).
void checkDriveParams(const DriveParams& p);
/// Sets one field after checking it; false when no field has `key`.
bool setDriveParam(DriveParams& p, const std::string& key, double value_si);
/// The values of every field, in driveParams() order.
std::vector<double> driveParamValues(const DriveParams& p);

/// Nut travel per motor radian k_x = p / (2 pi N) (m/rad), with core/torque's pitch and ratio.
double calcNutPerMotorRad();
/// Encoder counts per motor radian: core/torque's 1024 lines x 4 (quadrature) / 2 pi.
double calcCountsPerMotorRad();
/// Total inertia at the motor shaft (kg m^2).
double calcShaftInertia(const DriveParams& p);
/// eta_gear eta_screw eta_wire.
double calcTransmissionEfficiency(const DriveParams& p);
/// The winding current range the driver can deliver at speed omega: {lo, hi} (A).
std::pair<double, double> calcCurrentRange(const DriveParams& p, double omega_rad_s);

/// The drive's mechanical state at the motor shaft.
struct DriveState {
  double theta_rad = 0.0;    ///< motor angle; nut travel = k_x theta
  double omega_rad_s = 0.0;  ///< motor speed
};

/// Running energy integrals (J) since the start of the run.
struct EnergyLedger {
  double battery_J = 0.0;     ///< drawn from the pack
  double electrical_J = 0.0;  ///< delivered to the winding terminals (may fall when regenerating)
  double copper_J = 0.0;      ///< R i^2
  double motor_friction_J = 0.0;  ///< tau_motor omega
  double transmission_J = 0.0;    ///< tau_trans omega (gear, screw, wire)
  double driver_J = 0.0;          ///< P_bat - P_el (driver loss, dumped regeneration, standby)
  double wire_work_J = 0.0;       ///< integral of F_s dx_n
};

/// Everything the plant needs besides its state: the mechanism and its setting.
struct PlantContext {
  const DriveParams* drive = nullptr;
  const AssistModel* mechanism = nullptr;
  double beta_rad = 0.0;       ///< rod setting held by the ratchet
  double theta_arm_rad = 0.0;  ///< shoulder angle (held over the step)
};

/// Advances the drive by dt (s) at winding current `current_A` (held over the step) with
/// classical 4th-order Runge-Kutta on the state and on every energy integral.
void stepDrive(const PlantContext& c, double current_A, double dt_s, DriveState& s,
               EnergyLedger& e);

/// Instantaneous powers (W) at state s and current i, for the time series.
struct DrivePowers {
  double voltage_V = 0.0;     ///< winding voltage R i + k_e omega
  double electrical_W = 0.0;  ///< P_el
  double battery_W = 0.0;     ///< P_bat
};
DrivePowers calcDrivePowers(const DriveParams& p, const DriveState& s, double current_A);

}  // namespace exo::control
