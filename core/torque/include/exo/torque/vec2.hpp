#pragma once
// A point or direction in a mechanism's plane (m): the rope generators' torso frame
// (pulley_geometry.hpp) and the spring-cam's cam frame (spring_cam.hpp) both use it.

namespace exo::torque {

/// A point or direction in the mechanism's plane (m).
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

}  // namespace exo::torque
