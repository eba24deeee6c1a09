#pragma once
// The level table of the semi-active device (SPEC 4.3, 7) as the configuration file stores it:
// the one boundary between the torque model and the file. core/torque's motorised generator
// computes it (motorised_levels.hpp); the export takes a DeviceLevelTable and writes it unchanged.
//
// The drive (SPEC 4.3): motor -> gearhead (ratio N) -> ball screw (pitch p) -> nut. A spindle
// angle theta_s (rad) moves the nut x_n = p theta_s / (2 pi); the motor shaft turns N times the
// spindle; the encoder gives `counts_per_turn` counts per motor turn.

#include <cstdint>
#include <string>
#include <vector>

#include "exo/torque/motorised.hpp"

namespace exo::config {

/// Encoder counts per motor turn: the 1024-line Encoder 16 EASY read in quadrature by the EPOS4,
/// the torque model's value (docs/decisions.md D-CONFIG-12, D-TORQUE-B-7).
inline constexpr std::int64_t kCountsPerMotorTurn =
    std::int64_t{torque::kEncoderLinesPerTurn} * torque::kQuadrature;

/// Gearhead, screw and encoder; the defaults are core/torque's drive train of seed 002
/// (GP 22 S 333:1, 1 mm pitch, 4096 quadrature counts per motor turn).
struct Drive {
  double screw_pitch_m = torque::kSpindlePitch_m;      ///< ball-screw lead p (m per spindle turn)
  double gear_ratio = torque::kGearRatio;              ///< motor turns per spindle turn
  std::int64_t counts_per_turn = kCountsPerMotorTurn;  ///< encoder counts per motor turn
  bool operator==(const Drive&) const = default;
};

/// One row: a mode-switch position (0 = free, 1 low, 2 medium, 3 high).
struct Level {
  int level = 0;
  std::string name;                      ///< "free", "low", "medium", "high"
  double peak_torque_Nm = 0.0;           ///< assist torque at the PATA (N m); 0 in free mode
  double nut_travel_m = 0.0;             ///< nut position from the encoder's zero (m)
  double spring_extension_m = 0.0;       ///< spring group extension (m); <= 0 = wire slack
  double spindle_angle_rad = 0.0;        ///< spindle angle from the zero, 2 pi x_n / p (rad)
  std::int64_t motor_target_counts = 0;  ///< motor position command (encoder counts)
  bool operator==(const Level&) const = default;
};

/// The table for one wearer and one beta. levels[0] is free mode, then levels 1..3.
struct DeviceLevelTable {
  std::string model;      ///< which torque model made it (a mechanism id: "motorised")
  double beta_rad = 0.0;  ///< rail angle the table was computed for (rad)
  double pata_rad = 0.0;  ///< peak assistive torque angle at that beta (rad)
  std::vector<Level> levels;
  bool operator==(const DeviceLevelTable&) const = default;
};

/// Motor encoder counts for a spindle angle (rad), rounded to the nearest count.
std::int64_t motorCountsFromSpindleAngle(const Drive& drive, double spindle_angle_rad);

/// Spindle angle (rad) for a nut travel (m): 2 pi x_n / p.
double spindleAngleFromNutTravel(const Drive& drive, double nut_travel_m);

/// Encoder counts per spindle turn: gear_ratio * counts_per_turn, rounded.
std::int64_t countsPerSpindleTurn(const Drive& drive);

}  // namespace exo::config
