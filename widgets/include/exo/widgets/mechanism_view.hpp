#pragma once
// The mechanism view: the chosen torque generator drawn to scale at one arm angle, beside the
// torque plot. It paints core's drawing description (torque::buildMechanismDrawing, the same one
// `exostudio-cli mechanism-svg` writes as SVG): the rope or cable path, the pulleys or the cam,
// the spring with its extension and the force arm, labelled; a caption with the angle, torque,
// extension and phase; and a scrubber (a slider 0-180 deg in 0.1 deg steps and its value) to
// sweep the angle. It redraws when the angle or the mechanism's parameters change.

#include <QWidget>
#include <memory>

#include "exo/torque/mechanism.hpp"
#include "exo/torque/mechanism_drawing.hpp"
#include "exo/torque/preset.hpp"

class QLabel;
class QSlider;

namespace exo::widgets {

class MechanismCanvas;

class MechanismView : public QWidget {
  Q_OBJECT
 public:
  explicit MechanismView(QWidget* parent = nullptr);
  ~MechanismView() override;

  /// Draws `preset`'s mechanism with `values` (SI, params() order) at the current angle. An
  /// invalid set shows its reason instead of a drawing.
  void setMechanism(const torque::Preset& preset, const torque::ParamValues& values);
  /// No mechanism to draw (none chosen, or its set is invalid): shows `why`.
  void clearMechanism(const QString& why);

  /// The angle drawn (rad).
  double angle() const { return theta_rad_; }
  /// What is drawn now (invalid_reason set when nothing is).
  const torque::MechanismDrawing& drawing() const { return drawing_; }
  QLabel* caption() const { return caption_; }
  QSlider* scrubber() const { return slider_; }
  QLabel* angleLabel() const { return angle_label_; }
  /// How many drawings were built (for tests: a change redraws, a non-change does not).
  int drawCount() const { return draw_count_; }

 public slots:
  /// Draws the mechanism at shoulder flexion `theta_rad` (clamped to 0-180 deg); the scrubber
  /// follows without echoing angleChanged.
  void setAngle(double theta_rad);

 signals:
  /// The user moved the scrubber (rad).
  void angleChanged(double theta_rad);

 private:
  void redraw();

  std::unique_ptr<torque::Mechanism> mech_;
  torque::ParamValues values_;
  std::string title_;
  double theta_rad_;
  torque::MechanismDrawing drawing_;
  MechanismCanvas* canvas_;
  QLabel* caption_;
  QSlider* slider_;
  QLabel* angle_label_;
  int draw_count_ = 0;
};

}  // namespace exo::widgets
