#include "exo/common/units.hpp"
#include "exo/control/preview.hpp"

namespace exo::control {

CsvTable makePreviewTable(const PreviewSeries& s) {
  auto deg = [](const std::vector<double>& v) {
    std::vector<double> o;
    o.reserve(v.size());
    for (double x : v) o.push_back(radToDeg(x));
    return o;
  };
  auto mm = [](const std::vector<double>& v) {
    std::vector<double> o;
    o.reserve(v.size());
    for (double x : v) o.push_back(x * 1e3);
    return o;
  };
  return {{"time_s",
           "arm_deg",
           "switch_mode",
           "mode",
           "pata_deg",
           "beta_deg",
           "pata_captured",
           "motor_target_rad",
           "motor_actual_rad",
           "motor_target_counts",
           "motor_actual_counts",
           "nut_target_mm",
           "nut_travel_mm",
           "spring_force_N",
           "assist_torque_Nm",
           "motor_current_A",
           "motor_voltage_V",
           "electrical_power_W",
           "battery_power_W",
           "battery_energy_J",
           "load_torque_Nm",
           "inertial_torque_Nm",
           "shoulder_torque_Nm"},
          {s.time_s,
           deg(s.arm_rad),
           s.switch_mode,
           s.mode,
           deg(s.pata_rad),
           deg(s.beta_rad),
           s.captured,
           s.motor_target_rad,
           s.motor_actual_rad,
           s.motor_target_counts,
           s.motor_actual_counts,
           mm(s.nut_target_m),
           mm(s.nut_travel_m),
           s.spring_force_N,
           s.assist_torque_Nm,
           s.current_A,
           s.voltage_V,
           s.electrical_W,
           s.battery_W,
           s.battery_J,
           s.load_torque_Nm,
           s.inertial_torque_Nm,
           s.shoulder_torque_Nm}};
}

}  // namespace exo::control
