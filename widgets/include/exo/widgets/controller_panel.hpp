#pragma once
// The controller view of the semi-active (motorised, HIT-SASE) device: core/control's preview
// (mode machine, PATA capture, motor position loop, drive model; SPEC 4.3, 6) run on the
// project's wearer and motorised mechanism over the built-in default scenario
// (control::kDefaultScript), with live plots of arm angle and captured PATA, nut target and
// travel, assist torque, motor current and battery power, and a summary beside seed 002's
// figures. The gains, drive constants and mode-switch settings are editors generated from
// core/control's metadata; they are part of the project (its "controller" map, one undo step
// per edit through the window) and the device file's controller section comes from them.
//
// A run of the 420 s default scenario takes about a second, so it runs on a LongTask with a
// progress bar and Cancel; an edit during a run cancels it and runs the latest inputs
// (docs/decisions.md D-TASK-5). The policy is
// core/control's runCheckedPreview, the CLI's too: an unstable gain set (the linearised sampled
// loop, calcLoopStability) is not simulated, and the view shows the core's reason and no series.

#include <QWidget>
#include <memory>
#include <optional>
#include <string>

#include "exo/anthropometry/wearer.hpp"
#include "exo/control/controller_settings.hpp"
#include "exo/control/drive.hpp"
#include "exo/control/mode_machine.hpp"
#include "exo/control/position_loop.hpp"
#include "exo/control/preview.hpp"
#include "exo/control/preview_policy.hpp"
#include "exo/project/project_file.hpp"
#include "exo/torque/mechanism.hpp"

class QLabel;

namespace exo::widgets {

class ControllerPlots;
class CurvePlot;
class LongTask;
class ParamForm;

/// What one preview run produced. `error` set: nothing to plot (the reason).
using ControllerOutcome = control::PreviewOutcome;

/// Everything a run depends on (SI).
struct ControllerInputs {
  Wearer wearer = makeWearer({});
  torque::ParamValues
      mechanism;        ///< a MotorisedMechanism set (tau_low is replaced from the wearer)
  LoadCase load;        ///< the arm's posture, tool and parts: the shoulder effort (D-CONTROL-16)
  AssistTarget target;  ///< what level 1 follows (the project's: tool when chosen, parts)
  control::DriveParams drive;
  control::LoopParams loop = control::defaultLoopParams();
  control::ModeParams modes;
  double output_Hz = 20.0;  ///< time-series rate of the plots (D-STUDIO-CONTROL-1)
  bool operator==(const ControllerInputs& o) const;
};

/// One preview run of the default scenario (pure; used by the worker thread). `progress` hears
/// how far it is and may cancel it (exo::Cancelled).
ControllerOutcome calcControllerOutcome(const ControllerInputs& in, const Progress& progress = {});

class ControllerPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ControllerPanel(QWidget* parent = nullptr);
  ~ControllerPanel() override;

  /// The project's wearer and mechanism: `mechanism_id` a torque::makeMechanism id (empty =
  /// none) with its values (SI, params() order). Recomputes when anything changed. A mechanism
  /// other than "motorised" shows how to select the motorised generator instead.
  void setInputs(const WearerSpec& wearer, const LoadCase& load, const AssistTarget& target,
                 const std::string& mechanism_id, const torque::ParamValues& values);

  /// The controller settings as edited (SI).
  control::DriveParams drive() const;
  control::LoopParams loop() const;
  control::ModeParams modes() const;
  /// All three as one value (what the project file keeps).
  control::ControllerSettings settings() const;
  /// Shows `settings` without emitting edited() and reruns the preview when it applies.
  void setSettings(const control::ControllerSettings& settings);
  /// True when the project's mechanism is the motorised generator.
  bool applies() const { return applies_; }
  /// True while a run is in progress or queued.
  bool busy() const;
  /// Runs the preview, with its progress bar and Cancel.
  LongTask* task() const { return task_; }
  /// The outcome shown now (nullptr before the first run or when the preview does not apply).
  const ControllerOutcome* outcome() const { return shown_ ? &*shown_ : nullptr; }

  ParamForm* loopForm() const { return loop_form_; }
  ParamForm* driveForm() const { return drive_form_; }
  ParamForm* modeForm() const { return mode_form_; }
  CurvePlot* armPlot() const { return arm_plot_; }
  CurvePlot* nutPlot() const { return nut_plot_; }
  CurvePlot* torquePlot() const { return torque_plot_; }
  CurvePlot* powerPlot() const { return power_plot_; }
  QLabel* message() const { return message_; }
  QLabel* summary() const { return summary_; }

  /// `project` with the controller settings the panel shows.
  project::Project applyTo(project::Project project) const;

 signals:
  /// A run's outcome (or the not-applicable message) is on screen.
  void shown();
  /// The user changed a setting; `undo_label` names it ("Change Proportional gain").
  void edited(const QString& undo_label);

 private:
  void schedule();
  void startRun();
  void present(const ControllerOutcome& o);
  void clearPlots();
  QString summaryHtml(const ControllerOutcome& o) const;

  ParamForm* loop_form_;
  ParamForm* drive_form_;
  ParamForm* mode_form_;
  CurvePlot* arm_plot_;
  CurvePlot* nut_plot_;
  CurvePlot* torque_plot_;
  CurvePlot* power_plot_;
  ControllerPlots* plots_;
  QWidget* settings_box_;
  QWidget* summary_area_;
  QLabel* message_;
  QLabel* summary_;
  LongTask* task_;

  bool applies_ = false;
  std::string shown_mechanism_id_;          ///< the generator setInputs last saw
  std::optional<ControllerInputs> wanted_;  ///< latest inputs (when the preview applies)
  std::optional<ControllerInputs> shown_for_;
  std::optional<ControllerInputs> running_for_;  ///< the inputs of the run on task_
  std::optional<ControllerOutcome> shown_;
};

}  // namespace exo::widgets
