#pragma once
// The view state the views share, in one place beside the document (OpenSim Creator keeps its
// selection and hover on the model pair): the torque view's cursor angle, which the mechanism
// drawing follows and moves, and the 3D view's pose with where it came from (the cursor, a
// measurement, a click on the range-of-motion map). Views set it and follow it; none links to
// another view directly (issue 21). Not saved with the project, not undone.

#include <QObject>
#include <QString>
#include <cmath>

#include "exo/rom/kinematics.hpp"

namespace exo::studio {

class ViewState : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;

  /// The torque view's cursor, shoulder flexion (rad); NaN: none yet.
  double cursorAngle() const { return cursor_rad_; }
  /// NaN is ignored (the mouse left the plot: the angle stays); a change below 1e-9 rad, a
  /// deg <-> rad round trip, is none.
  void setCursorAngle(double theta_rad) {
    if (std::isnan(theta_rad) || std::abs(theta_rad - cursor_rad_) < 1e-9) return;
    cursor_rad_ = theta_rad;
    emit cursorAngleChanged(theta_rad);
    setPose({0.0, theta_rad}, tr("the torque view's cursor"));  // the arm in the sagittal plane
  }

  /// The 3D view's pose (theta_h, theta_s) and what set it, in words.
  rom::ShoulderAngles pose() const { return pose_; }
  QString poseSource() const { return pose_source_; }
  void setPose(rom::ShoulderAngles pose, const QString& source) {
    pose_ = pose;
    pose_source_ = source;
    emit poseChanged(pose, source);
  }

 signals:
  void cursorAngleChanged(double theta_rad);
  void poseChanged(rom::ShoulderAngles pose, const QString& source);

 private:
  double cursor_rad_ = std::nan("");
  rom::ShoulderAngles pose_{};
  QString pose_source_;
};

}  // namespace exo::studio
