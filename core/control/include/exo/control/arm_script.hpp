#pragma once
// What drives a preview: the shoulder angle over time (recorded or scripted) and the switch
// presses. A recorded trajectory is a CSV with columns time_s and shoulder_deg (the columns
// `exostudio-cli measure --csv` writes; other columns are ignored, '#' lines are comments).

#include <string>
#include <vector>

namespace exo::control {

/// Shoulder flexion over time; linear between samples, held beyond the ends.
struct ArmTrajectory {
  std::vector<double> time_s;         ///< strictly increasing
  std::vector<double> theta_rad;      ///< shoulder flexion (rad)
  std::string source;                 ///< file name or script name
  std::vector<std::string> warnings;  ///< "trajectory <name> line 9: ..." (a row cut short, say)
  double at(double t_s) const;
  double duration() const { return time_s.empty() ? 0.0 : time_s.back(); }
};

/// Half-width of the window over which the preview takes the arm's angular acceleration (s):
/// a trajectory's kink becomes a push spread over 0.2 s (docs/decisions.md D-CONTROL-16).
inline constexpr double kArmAccelerationWindow_s = 0.1;

/// Angular acceleration of `arm` at `t_s` (rad/s^2), as the centred second difference
/// (theta(t + h) - 2 theta(t) + theta(t - h)) / h^2 with h = `half_width_s` (held beyond the
/// ends). That is the trajectory's own acceleration averaged with a triangular weight of
/// half-width h: a kink from omega_1 to omega_2 (the corner of a piecewise-linear script)
/// becomes a triangle of area omega_2 - omega_1, and a smooth motion's acceleration is kept to
/// (1 - (w h)^2 / 12) at angular frequency w. InputError unless 1 ms <= h <= 1 s.
double calcArmAcceleration(const ArmTrajectory& arm, double t_s,
                           double half_width_s = kArmAccelerationWindow_s);

/// Parses CSV text. Never crashes: InputError naming `name`, the line and the problem for a
/// missing column, a non-number, a non-finite value, an angle outside -90..200 deg, time not
/// increasing, fewer than 2 rows or a negative start time. What may be a file cut short (a row
/// with fewer cells than the header, no newline after the last row) is read with a warning in
/// ArmTrajectory::warnings (csv_read.hpp).
ArmTrajectory parseTrajectoryCsv(const std::string& text, const std::string& name);
/// Reads and parses a file (a file that cannot be read is bad input too: InputError).
ArmTrajectory loadTrajectoryCsv(const std::string& path);

/// A switch press: at time_s (s) the mode switch is set to `mode` (-1..3).
struct SwitchEvent {
  double time_s = 0.0;
  int mode = 0;
};

/// Parses "T=MODE", e.g. "12.5=1" or "3=-1". InputError for anything else.
SwitchEvent parseSwitchEvent(const std::string& text);

/// A built-in scenario.
struct Script {
  std::string name;
  std::string description;
  ArmTrajectory arm;
  std::vector<SwitchEvent> switches;
  int initial_mode = 0;  ///< the nut starts at rest at this mode's travel
  double duration_s = 0.0;
};

/// "paper" (seed 002's operating sequence: walk in free mode, -1 and raise the arm to capture
/// the PATA, lower it, levels 1 -> 2 -> 3 -> 1 with overhead work, -1 to reset, back to 0),
/// "levels" (starts at level 1 with the arm at 90 deg, then 2 and 3), "free" (free mode, arm
/// swings 0-150 deg). InputError naming the scripts for another name.
Script makeScript(const std::string& name);
std::vector<std::string> scriptNames();

}  // namespace exo::control
