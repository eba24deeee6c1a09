#pragma once
// Paints a torque::MechanismDrawing with QPainter, fitted to the widget with the aspect kept
// (private to the mechanism view). Colours and widths by ink, as the SVG writer's stylesheet.

#include <QWidget>

#include "exo/torque/mechanism_drawing.hpp"

namespace exo::widgets {

class MechanismCanvas : public QWidget {
 public:
  explicit MechanismCanvas(QWidget* parent = nullptr);
  /// What to paint (copied); an invalid drawing paints its reason.
  void setDrawing(const torque::MechanismDrawing& d);
  /// Pixels per metre of the last paint (0 before the first).
  double scale() const { return scale_; }
  QSize minimumSizeHint() const override { return {150, 200}; }
  QSize sizeHint() const override { return {320, 420}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  torque::MechanismDrawing drawing_;
  double scale_ = 0.0;
};

}  // namespace exo::widgets
