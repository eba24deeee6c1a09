#pragma once
// What the controller view draws of one preview run: four plots against time (arm angle and the
// captured PATA; nut target, actual and the levels; assist torque and tau_d; motor current and
// battery power) in a 2 x 2 grid. One widget for the studio's controller view and
// `exostudio-cli preview --plot`, so both show the same plots.

#include <QWidget>

#include "exo/control/preview.hpp"

namespace exo::widgets {

class CurvePlot;

class ControllerPlots : public QWidget {
  Q_OBJECT
 public:
  explicit ControllerPlots(QWidget* parent = nullptr);

  /// Draws the series and markers of `result`.
  void draw(const control::PreviewResult& result);
  /// Removes every curve (no run to show).
  void clearCurves();

  CurvePlot* armPlot() const { return arm_; }
  CurvePlot* nutPlot() const { return nut_; }
  CurvePlot* torquePlot() const { return torque_; }
  CurvePlot* powerPlot() const { return power_; }

 private:
  CurvePlot* arm_;
  CurvePlot* nut_;
  CurvePlot* torque_;
  CurvePlot* power_;
};

}  // namespace exo::widgets
