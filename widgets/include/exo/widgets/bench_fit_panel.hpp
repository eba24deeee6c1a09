#pragma once
// Fit from the studio (issue 11): open a bench CSV (the format `exostudio-cli fit --data`
// reads: angle_deg,torque_Nm), choose the generator's parameters to fit, and see the measured
// points, the model now, the fitted curve and the residuals. The fit (torque::fitToMeasured, the
// CLI's own call) runs on a worker thread with a progress bar and Cancel; "Take the fitted
// values" hands them to the window, which makes them one undo step.

#include <QWidget>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exo/project/project_file.hpp"
#include "exo/torque/bench_data.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/preset.hpp"

class QLabel;
class QListWidget;
class QPushButton;

namespace exo::widgets {

class CurvePlot;
class LongTask;

class BenchFitPanel : public QWidget {
  Q_OBJECT
 public:
  explicit BenchFitPanel(QWidget* parent = nullptr);

  /// The project's generator: its preset and values (SI, params() order). A new mechanism
  /// resets the parameter choice; a fit done for other values is dropped.
  void setMechanism(const torque::Preset& preset, const torque::ParamValues& values);
  /// Reads a bench CSV; false with the reader's line-numbered reason in message().
  bool openData(const QString& path);
  /// Ticks the parameters to fit (by key); unknown keys are ignored.
  void chooseKeys(const std::vector<std::string>& keys);
  std::vector<std::string> chosenKeys() const;
  /// Starts the fit on the worker thread (false with the reason when it cannot start).
  bool startFit();
  /// The last finished fit for the current values, if any.
  const std::optional<torque::FitResult>& fit() const { return fit_; }
  /// Emits edited; applyTo then gives the project with the fitted values.
  void takeFit();

  QString message() const;
  LongTask* task() const { return task_; }
  CurvePlot* plot() const { return plot_; }
  CurvePlot* residualPlot() const { return residuals_; }
  QListWidget* keyList() const { return keys_; }
  QPushButton* fitButton() const { return fit_button_; }
  QPushButton* takeButton() const { return take_button_; }
  QLabel* resultLabel() const { return result_; }

  /// `project` with the generator at the fitted values taken (Take), as they were fitted.
  project::Project applyTo(project::Project project) const;

 signals:
  /// The user took the fit; `what` names the step for undo.
  void edited(const QString& what);

 private:
  void showMessage(const QString& text, bool error);
  void redraw();

  std::optional<torque::Preset> preset_;
  std::unique_ptr<torque::Mechanism> mech_;
  torque::ParamValues values_;
  std::optional<torque::MeasuredCurve> data_;
  QString data_name_;
  std::optional<torque::FitResult> fit_;
  QLabel* file_label_;
  QListWidget* keys_;
  QPushButton* fit_button_;
  QPushButton* take_button_;
  LongTask* task_;
  QLabel* message_;
  QLabel* result_;
  CurvePlot* plot_;
  CurvePlot* residuals_;
};

}  // namespace exo::widgets
