// Joint angles in the sagittal plane from segment directions in a side view.
//
// A segment's direction in the image is a 2D vector in pixel coordinates (x right, y down).
// The rotation that turns the proximal segment's axis onto the distal segment's axis is the
// joint angle. atan2(cross, dot) gives it in the image's own sense (positive from +x toward
// +y, i.e. clockwise on screen); a wearer facing +x raises the arm from +y toward +x, which
// is the negative image sense, so forward = -image sense for Facing::Right and +image sense
// for Facing::Left. docs/decisions.md D-IMAGING-2.

#include "exo/imaging/joint_angles.hpp"

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"

namespace exo::imaging {
namespace {
void requireDirection(Vec2 v, const char* what) {
  const double n = std::hypot(v.x, v.y);
  if (!std::isfinite(n) || n <= 0.0)
    throw InputError("points",
                     std::string("the ") + what +
                         " has no direction: two of its points coincide or are not finite");
}
}  // namespace

double calcForwardRotation(Vec2 from, Vec2 to, Facing facing) {
  requireDirection(from, "first segment");
  requireDirection(to, "second segment");
  const double cross = from.x * to.y - from.y * to.x;
  const double dot = from.x * to.x + from.y * to.y;
  const double image_sense = std::atan2(cross, dot);  // (-pi, pi], +x toward +y
  const double forward = facing == Facing::Right ? -image_sense : image_sense;
  return wrapElbowAngle(forward);
}

double wrapShoulderAngle(double rad) {
  // D-IMAGING-2: [-90, 270) deg keeps extension negative and overhead flexion continuous.
  double w = std::fmod(rad + kPi / 2.0, 2.0 * kPi);
  if (w < 0.0) w += 2.0 * kPi;
  return w - kPi / 2.0;
}

double wrapElbowAngle(double rad) {
  double w = std::fmod(rad + kPi, 2.0 * kPi);
  if (w <= 0.0) w += 2.0 * kPi;
  return w - kPi;
}

JointAngles calcJointAngles(Vec2 trunk_axis, Vec2 upper_arm_axis, Vec2 forearm_axis,
                            Facing facing) {
  JointAngles a;
  a.shoulder_rad = wrapShoulderAngle(calcForwardRotation(trunk_axis, upper_arm_axis, facing));
  a.elbow_rad = calcForwardRotation(upper_arm_axis, forearm_axis, facing);
  return a;
}

double calcThreePointAngle(Vec2 a, Vec2 vertex, Vec2 c) {
  const Vec2 u{a.x - vertex.x, a.y - vertex.y}, v{c.x - vertex.x, c.y - vertex.y};
  requireDirection(u, "first ray (point 1 to point 2)");
  requireDirection(v, "second ray (point 2 to point 3)");
  return std::atan2(std::abs(u.x * v.y - u.y * v.x), u.x * v.x + u.y * v.y);
}

double calcShoulderFromPoints(Vec2 hip, Vec2 shoulder, Vec2 elbow, Facing facing) {
  const Vec2 trunk{hip.x - shoulder.x, hip.y - shoulder.y};  // distal: shoulder toward hip
  const Vec2 arm{elbow.x - shoulder.x, elbow.y - shoulder.y};
  return wrapShoulderAngle(calcForwardRotation(trunk, arm, facing));
}

double calcElbowFromPoints(Vec2 shoulder, Vec2 elbow, Vec2 wrist, Facing facing) {
  const Vec2 upper{elbow.x - shoulder.x, elbow.y - shoulder.y};
  const Vec2 fore{wrist.x - elbow.x, wrist.y - elbow.y};
  return calcForwardRotation(upper, fore, facing);
}

}  // namespace exo::imaging
