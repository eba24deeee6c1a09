#include "exo/widgets/orbit_camera.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace exo::widgets {

void OrbitCamera::orbit(double dyaw_rad, double dpitch_rad) {
  yaw_rad = std::remainder(yaw_rad + dyaw_rad, 2.0 * 3.14159265358979323846);
  pitch_rad = std::clamp(pitch_rad + dpitch_rad, -kMaxPitch_rad, kMaxPitch_rad);
}

void OrbitCamera::pan(double dx_px, double dy_px, int height_px) {
  if (height_px <= 0) return;
  // Metres per pixel at the target's depth.
  const double m_per_px = 2.0 * distance_m * std::tan(fov_y_rad / 2.0) / height_px;
  target_m += (-dx_px * right() + dy_px * screenUp()) * m_per_px;
}

void OrbitCamera::zoom(double steps) {
  distance_m = std::clamp(distance_m * std::pow(0.85, steps), kMinDistance_m, kMaxDistance_m);
}

Eigen::Vector3d OrbitCamera::eye() const {
  const Eigen::Vector3d outer(-1.0, 0.0, 0.0), front(0.0, 1.0, 0.0);
  const Eigen::Vector3d dir =
      std::cos(pitch_rad) * (std::cos(yaw_rad) * outer + std::sin(yaw_rad) * front) +
      std::sin(pitch_rad) * worldUp();
  return target_m + distance_m * dir;
}

Eigen::Vector3d OrbitCamera::forward() const {
  return (target_m - eye()).normalized();
}

Eigen::Vector3d OrbitCamera::right() const {
  return forward().cross(worldUp()).normalized();
}

Eigen::Vector3d OrbitCamera::screenUp() const {
  return right().cross(forward());
}

Eigen::Matrix4d OrbitCamera::viewMatrix() const {
  const Eigen::Vector3d f = forward(), s = right(), u = screenUp(), e = eye();
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = s.transpose();
  v.block<1, 3>(1, 0) = u.transpose();
  v.block<1, 3>(2, 0) = -f.transpose();
  v(0, 3) = -s.dot(e);
  v(1, 3) = -u.dot(e);
  v(2, 3) = f.dot(e);
  return v;
}

Eigen::Matrix4d OrbitCamera::projectionMatrix(double aspect) const {
  const double t = 1.0 / std::tan(fov_y_rad / 2.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (kFar_m + kNear_m) / (kNear_m - kFar_m);
  p(2, 3) = 2.0 * kFar_m * kNear_m / (kNear_m - kFar_m);
  p(3, 2) = -1.0;
  return p;
}

std::optional<Eigen::Vector3d> OrbitCamera::project(const Eigen::Vector3d& p, int width,
                                                    int height) const {
  if (width <= 0 || height <= 0) return std::nullopt;
  const Eigen::Vector4d c = viewMatrix() * p.homogeneous();
  const double depth = -c.z();
  if (depth < kNear_m) return std::nullopt;
  const Eigen::Vector4d clip = projectionMatrix(double(width) / height) * c;
  const double x = (clip.x() / clip.w() + 1.0) * 0.5 * width;
  const double y = (1.0 - clip.y() / clip.w()) * 0.5 * height;
  return Eigen::Vector3d(x, y, depth);
}

}  // namespace exo::widgets
