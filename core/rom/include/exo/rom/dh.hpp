#pragma once
// Modified (Craig) Denavit-Hartenberg kinematics, the convention of seed 001's tables I and II:
// row i holds (alpha_{i-1}, a_{i-1}, d_i, theta_i) and
//     T_{i-1,i} = RotX(alpha_{i-1}) * TransX(a_{i-1}) * RotZ(theta_i) * TransZ(d_i).
// Angles in rad, lengths in m.

#include <Eigen/Geometry>
#include <span>

namespace exo::rom {

/// One row of a modified-DH table.
struct DhRow {
  double alpha_rad = 0.0;  ///< alpha_{i-1}: twist about the previous x axis (rad)
  double a_m = 0.0;        ///< a_{i-1}: offset along the previous x axis (m)
  double d_m = 0.0;        ///< d_i: offset along the new z axis (m)
  double theta_rad = 0.0;  ///< theta_i: rotation about the new z axis (rad)
};

/// The pose of frame i in frame i-1 for one row.
Eigen::Isometry3d dhTransform(const DhRow& row);

/// The pose of the chain's last frame in its base frame (product of the rows in order).
Eigen::Isometry3d calcChainPose(std::span<const DhRow> rows);

}  // namespace exo::rom
