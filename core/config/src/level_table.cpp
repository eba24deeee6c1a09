#include "exo/config/level_table.hpp"

#include <cmath>

#include "exo/common/units.hpp"

namespace exo::config {

std::int64_t motorCountsFromSpindleAngle(const Drive& drive, double spindle_angle_rad) {
  const double motor_turns = spindle_angle_rad / (2.0 * kPi) * drive.gear_ratio;
  return std::llround(motor_turns * static_cast<double>(drive.counts_per_turn));
}

double spindleAngleFromNutTravel(const Drive& drive, double nut_travel_m) {
  return 2.0 * kPi * nut_travel_m / drive.screw_pitch_m;
}

std::int64_t countsPerSpindleTurn(const Drive& drive) {
  return std::llround(drive.gear_ratio * static_cast<double>(drive.counts_per_turn));
}

}  // namespace exo::config
