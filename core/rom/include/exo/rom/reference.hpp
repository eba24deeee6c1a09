#pragma once
// Measured shoulder ROM of the two papers, shown beside the simulation (SPEC section 5).
// Angles in rad (published in deg; the values below are the papers' own two-decimal figures).

#include <string>
#include <vector>

namespace exo::rom {

/// One movement measured without and with a device: mean and standard deviation (rad).
struct MeasuredRom {
  std::string key;    ///< machine name, e.g. "sagittal_fe", "flexion"
  std::string label;  ///< human name as in the paper
  double without_rad = 0.0;
  double without_sd_rad = 0.0;
  double with_rad = 0.0;
  double with_sd_rad = 0.0;
};

/// A published table of measured ROM.
struct MeasuredRomTable {
  std::string id;      ///< "hit_pose_2025" or "bowden_cable_2023"
  std::string device;  ///< the device worn
  std::string source;  ///< citation with the table number
  std::string method;  ///< who was measured, how
  std::vector<MeasuredRom> rows;
};

/// Seed 001, table V: maximum sagittal and horizontal F/E angle without / with HIT-POSE.
const MeasuredRomTable& measuredRomHitPose();

/// Seed 000, table 2: six shoulder movements without / with the Bowden-cable exoskeleton.
const MeasuredRomTable& measuredRomBowdenCable();

/// Both tables, seed 001 first.
std::vector<const MeasuredRomTable*> measuredRomTables();

}  // namespace exo::rom
