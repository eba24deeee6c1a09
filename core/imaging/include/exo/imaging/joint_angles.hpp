#pragma once
// Joint angles from segment directions in a side view (sagittal plane), and the manual
// three-point fallback. Image coordinates: pixels, x to the right, y down (OpenCV's).
//
// Conventions (SPEC 2, docs/decisions.md D-IMAGING-2):
//  - Each segment has a distal axis: trunk from shoulder toward hip, upper arm from shoulder
//    to elbow, forearm from elbow to wrist. Standing upright with the arm hanging, all three
//    point down and both angles are 0.
//  - Shoulder flexion = rotation from the trunk axis to the upper-arm axis, positive forward:
//    0 = arm hanging, 90 deg = horizontal forward, 180 deg = straight up. Reported in
//    [-90, 270) deg so that extension is negative and over-head flexion does not wrap.
//  - Elbow flexion = rotation from the upper-arm axis to the forearm axis, positive in the
//    same (forward) sense, 0 = straight; reported in (-180, 180] deg.
//  - "Forward" follows Facing: a wearer facing +x (Right) turns the arm from +y toward +x.

#include "exo/imaging/marker_setup.hpp"

namespace exo::imaging {

/// A point or direction in image coordinates (pixels; x right, y down).
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

struct JointAngles {
  double shoulder_rad = 0.0;  ///< shoulder flexion (rad), SPEC 2 convention
  double elbow_rad = 0.0;     ///< elbow flexion (rad), 0 = straight
};

/// Rotation (rad, in (-pi, pi]) that turns direction `from` onto direction `to`, positive in
/// the wearer's forward sense for `facing`. InputError when either has zero length.
double calcForwardRotation(Vec2 from, Vec2 to, Facing facing);

/// Joint angles from the three distal axes (any length > 0), in MarkedSegment order.
JointAngles calcJointAngles(Vec2 trunk_axis, Vec2 upper_arm_axis, Vec2 forearm_axis, Facing facing);

/// Wraps an angle (rad) into the shoulder range [-pi/2, 3 pi/2).
double wrapShoulderAngle(double rad);
/// Wraps an angle (rad) into (-pi, pi].
double wrapElbowAngle(double rad);

/// Unsigned angle (rad, 0..pi) at `vertex` between the rays to `a` and to `c`. InputError when
/// a point coincides with the vertex.
double calcThreePointAngle(Vec2 a, Vec2 vertex, Vec2 c);

/// Manual fallback for the shoulder: points on the trunk below the shoulder (hip), the
/// shoulder and the elbow, picked on a side photo. Signed flexion (rad) as above.
double calcShoulderFromPoints(Vec2 hip, Vec2 shoulder, Vec2 elbow, Facing facing);
/// Manual fallback for the elbow: shoulder, elbow and wrist. Signed flexion (rad) as above.
double calcElbowFromPoints(Vec2 shoulder, Vec2 elbow, Vec2 wrist, Facing facing);

}  // namespace exo::imaging
