#pragma once
// The studio's 3D view: the wearer's arm and the chosen device posed at one shoulder angle
// (SceneView), with the pose's two angles as sliders, a caption saying where the pose came from
// (the torque view's cursor, a pose picked on the ROM view's map, the measured angle, or the
// sliders) and whether the exoskeleton follows it or collides, and a Reset view button. The
// studio sets what it shows; the panel only builds the scene (arm_scene.hpp).

#include <QString>
#include <QWidget>

#include "exo/widgets/arm_scene.hpp"

class QLabel;
class QPushButton;
class QSlider;

namespace exo::widgets {

class SceneView;

class ArmViewPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ArmViewPanel(QWidget* parent = nullptr);

  /// The meshes to pose (loadSceneMeshes); `error` non-empty: they could not be read, and the
  /// view says so instead of drawing.
  void setMeshes(SceneMeshes meshes, const QString& error = {});
  /// The wearer, the task's elbow flexion, the shoulder design and the device (SI). The pose
  /// is kept.
  void setInputs(const SceneInputs& inputs, const QString& device_title);
  /// Shows the wearer at `pose` (rad); `source` says where it came from ("the torque view's
  /// cursor"). The sliders follow without echoing.
  void setPose(rom::ShoulderAngles pose, const QString& source);
  rom::ShoulderAngles pose() const { return inputs_.pose; }

  SceneView* view() const { return view_; }
  QLabel* caption() const { return caption_; }
  QLabel* note() const { return note_; }
  QSlider* sagittalSlider() const { return sagittal_; }
  QSlider* horizontalSlider() const { return horizontal_; }
  QPushButton* resetButton() const { return reset_; }

 private:
  void rebuild();

  SceneMeshes meshes_;
  QString mesh_error_;
  SceneInputs inputs_;
  QString device_title_;
  QString source_;
  SceneView* view_;
  QLabel* caption_;
  QLabel* note_;
  QSlider* sagittal_;
  QLabel* sagittal_value_;
  QSlider* horizontal_;
  QLabel* horizontal_value_;
  QPushButton* reset_;
};

}  // namespace exo::widgets
