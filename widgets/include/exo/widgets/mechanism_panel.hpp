#pragma once
// The mechanism panel: pick a preset (a torque generator with its published or fitted
// parameters), then edit its parameters in a form generated from the mechanism's metadata.
// An invalid parameter set is reported in the panel with its reason; it never reaches the plot.

#include <QWidget>
#include <memory>
#include <vector>

#include "exo/project/project_file.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/torque/preset.hpp"

class QComboBox;
class QGroupBox;
class QLabel;
class QMenu;
class QPushButton;
class QToolButton;
class QVBoxLayout;

namespace exo::widgets {

class ParamEditor;
class ParamForm;

class MechanismPanel : public QWidget {
  Q_OBJECT
 public:
  explicit MechanismPanel(std::vector<torque::Preset> presets, QWidget* parent = nullptr);

  const std::vector<torque::Preset>& presets() const { return presets_; }
  /// Replaces the list (the user saved, renamed or deleted a preset) without emitting
  /// changed(): the chosen preset and its values stay when it is still in the list.
  void setPresets(std::vector<torque::Preset> presets);
  /// The menu of the "Presets" button beside the list; the studio fills it (save as, rename,
  /// delete: files are the app's business).
  QMenu* presetMenu() const { return preset_menu_; }
  /// The chosen preset (its name, mechanism id and original values).
  const torque::Preset& preset() const;
  const torque::Mechanism& mechanism() const { return *mechanism_; }
  /// The values being edited (SI, in the mechanism's params() order).
  torque::ParamValues values() const;
  ParamForm* form() const { return form_; }

  /// Shows preset `name` with `values` (empty = the preset's own) without emitting changed().
  /// Returns false when there is no such preset or the values do not fit its mechanism.
  bool select(const std::string& name, const torque::ParamValues& values);
  /// A line under the form: the invalid-geometry reason (red); empty hides it.
  void setMessage(const QString& text);
  /// Parameters whose value the studio derives (e.g. the motorised device's low-level torque
  /// from the wearer): their editors are read-only, with `why` as tooltip.
  void setDerived(const std::vector<std::string>& keys, const QString& why);
  /// What one step of each editor does to the peak torque and the PATA (from
  /// torque::calcSensitivities for the current values, SI per SI unit); empty hides the table.
  void setSensitivities(const std::vector<torque::Sensitivity>& sensitivities);
  QLabel* sensitivityTable() const { return sensitivity_; }
  /// The task angle the beta solver aims the PATA at (rad; the project's task).
  void setTaskAngle(double task_rad);
  QPushButton* solveBetaButton() const { return solve_beta_; }

  /// `project` with the panel's generator: its preset at the values shown (unchanged when no
  /// preset is installed).
  project::Project applyTo(project::Project project) const;

 signals:
  /// The preset or any value changed (once per real change); `what` names it for undo.
  void edited(const QString& what);
  /// A parameter's slider is being dragged (the changes in between are one gesture).
  void dragStarted();
  void dragFinished();

 private:
  void rebuildForm(const torque::ParamValues& values);
  void fillPresetBox();

  std::vector<torque::Preset> presets_;
  std::size_t current_ = 0;
  std::unique_ptr<torque::Mechanism> mechanism_;
  QComboBox* preset_box_;
  QMenu* preset_menu_;
  QToolButton* preset_actions_;
  QLabel* description_;
  QVBoxLayout* form_holder_;
  ParamForm* form_ = nullptr;
  QPushButton* reset_;
  QLabel* message_;
  QGroupBox* sensitivity_box_;
  QLabel* sensitivity_;
  QWidget* task_row_;
  double task_angle_rad_ = LoadCase{}.task_angle_rad;
  QPushButton* solve_beta_;
  std::vector<std::string> derived_;
  QString derived_why_;
};

}  // namespace exo::widgets
