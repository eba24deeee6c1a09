#pragma once
// The 3D view's camera: it orbits a target point at a distance, looking at it, with the world's
// up the wearer's up (-z of core/rom's frame 0). Yaw 0 looks at the right arm from its outer
// side (from -x), yaw 90 deg from the front (from +y); pitch is the height above the horizon.
// The software and the OpenGL renderer project through the same matrices. Lengths in m.

#include <Eigen/Core>
#include <optional>

namespace exo::widgets {

struct OrbitCamera {
  Eigen::Vector3d target_m{0.0, 0.22, -0.08};  ///< frame 0 (m)
  double yaw_rad = 0.6;                        ///< about the world's up
  double pitch_rad = 0.2;                      ///< above the horizon, within +-kMaxPitch
  double distance_m = 2.3;                     ///< eye to target, within kMin..kMaxDistance
  double fov_y_rad = 0.61;                     ///< vertical field of view (35 deg)

  static constexpr double kMaxPitch_rad = 1.5;  ///< 86 deg: the view never flips over the top
  static constexpr double kMinDistance_m = 0.3, kMaxDistance_m = 8.0;
  static constexpr double kNear_m = 0.05, kFar_m = 50.0;

  /// The camera a reset returns to (Home, double-click, the Reset button).
  static OrbitCamera home() { return {}; }

  /// Turns about the target by (dyaw, dpitch) rad; pitch stays within +-kMaxPitch.
  void orbit(double dyaw_rad, double dpitch_rad);
  /// Moves the target in the view plane by a mouse drag of (dx, dy) px in a viewport `height_px`
  /// high, so that the point under the mouse follows it at the target's depth.
  void pan(double dx_px, double dy_px, int height_px);
  /// Moves closer by `steps` wheel notches (negative: away), 15 % a notch, within the limits.
  void zoom(double steps);

  Eigen::Vector3d eye() const;
  /// The world's up, frame 0: -z.
  static Eigen::Vector3d worldUp() { return {0.0, 0.0, -1.0}; }
  /// Camera axes in frame 0: right, up (on the screen) and forward (into the screen).
  Eigen::Vector3d right() const;
  Eigen::Vector3d screenUp() const;
  Eigen::Vector3d forward() const;

  /// World to camera (OpenGL convention: the camera looks down its -z).
  Eigen::Matrix4d viewMatrix() const;
  /// Camera to clip space for a viewport of `aspect` = width / height.
  Eigen::Matrix4d projectionMatrix(double aspect) const;

  /// Where `p` (frame 0) lands in a viewport of width x height px: (x px, y px, distance along
  /// the view direction in m); empty when the point is behind the near plane.
  std::optional<Eigen::Vector3d> project(const Eigen::Vector3d& p, int width, int height) const;
};

}  // namespace exo::widgets
