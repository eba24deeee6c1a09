#pragma once
// The level table of the semi-active device (SPEC 4.3, 7): the one boundary between the torque
// model and the configuration file. Whatever model computes it (today the closed form of
// level_table_spec43.hpp, at merge core/torque's motorised generator), the export takes a
// LevelTable and writes it unchanged.
//
// The drive (SPEC 4.3): motor -> gearhead (ratio N) -> ball screw (pitch p) -> nut. A spindle
// angle theta_s (rad) moves the nut x_n = p theta_s / (2 pi); the motor shaft turns N times the
// spindle; the encoder gives `counts_per_turn` counts per motor turn.

#include <cstdint>
#include <string>
#include <vector>

namespace exo::config {

/// Gearhead, screw and encoder (seed 002: GP 22 S 333:1, 1 mm pitch, 1024 counts per turn).
struct Drive {
  double screw_pitch_m = 0.001;      ///< ball-screw lead p (m per spindle turn)
  double gear_ratio = 333.0;         ///< motor turns per spindle turn
  std::int64_t counts_per_turn = 1024;  ///< encoder counts per motor turn
  bool operator==(const Drive&) const = default;
};

/// One row: a mode-switch position (0 = free, 1 low, 2 medium, 3 high).
struct Level {
  int level = 0;
  std::string name;                     ///< "free", "low", "medium", "high"
  double peak_torque_Nm = 0.0;          ///< assist torque at the PATA (N m); 0 in free mode
  double nut_travel_m = 0.0;            ///< nut position from the encoder's zero (m)
  double spring_extension_m = 0.0;      ///< spring group extension (m); <= 0 = wire slack
  double spindle_angle_rad = 0.0;       ///< spindle angle from the zero, 2 pi x_n / p (rad)
  std::int64_t motor_target_counts = 0; ///< motor position command (encoder counts)
  bool operator==(const Level&) const = default;
};

/// The table for one wearer and one beta. levels[0] is free mode, then levels 1..3.
struct LevelTable {
  std::string model;            ///< which torque model made it, e.g. "spec43_closed_form"
  double beta_rad = 0.0;        ///< rail angle the table was computed for (rad)
  double pata_rad = 0.0;        ///< peak assistive torque angle at that beta (rad)
  std::vector<Level> levels;
  bool operator==(const LevelTable&) const = default;
};

/// Motor encoder counts for a spindle angle (rad), rounded to the nearest count.
std::int64_t motorCountsFromSpindleAngle(const Drive& drive, double spindle_angle_rad);

/// Spindle angle (rad) for a nut travel (m): 2 pi x_n / p.
double spindleAngleFromNutTravel(const Drive& drive, double nut_travel_m);

/// Encoder counts per spindle turn: gear_ratio * counts_per_turn, rounded.
std::int64_t countsPerSpindleTurn(const Drive& drive);

}  // namespace exo::config
