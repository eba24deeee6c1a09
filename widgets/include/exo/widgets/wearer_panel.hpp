#pragma once
// The wearer panel: stature, body mass, sex and segment table of the wearer, and the task
// (elbow flexion, tool, the angle the task is held at) and the device's parts on the arm
// (PartsEditor). Numeric editors are generated from core metadata (wearerParams(),
// loadCaseParams()).
//
// The panel edits the load case it was given, field by field: a change of one field replaces
// only that field.

#include <QWidget>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"
#include "exo/project/project_file.hpp"
#include "exo/project/results.hpp"

class QCheckBox;
class QComboBox;
class QLabel;

namespace exo::widgets {

class ParamEditor;
class PartsEditor;

class WearerPanel : public QWidget {
  Q_OBJECT
 public:
  explicit WearerPanel(QWidget* parent = nullptr);

  WearerSpec wearerSpec() const;
  /// The load case last given to setValues() with the panel's fields applied.
  LoadCase loadCase() const;
  /// Shows these values without emitting edited().
  void setValues(const WearerSpec& wearer, const LoadCase& load);
  /// A line under the form: a fit warning (amber) or an input error (red); empty hides it.
  void setMessage(const QString& text, bool is_error);
  /// The document's load result: Winter against de Leva (the load at 90° and the peak) and what
  /// each part adds. The panel computes none of it (issue 21: results are the document's).
  void showLoadResult(const project::LoadResult& result);
  /// Winter against de Leva for the shown wearer and task: the load at 90° and the peak.
  QLabel* tableComparison() const { return tables_; }

  /// `project` with the panel's fields: the wearer and the load case it shows (every edit
  /// panel has applyTo and edited: the document takes them alike, D-ONE-15).
  project::Project applyTo(project::Project project) const;

 signals:
  /// Emitted once per real change of any field, with the undo step's label ("Change Stature").
  void edited(const QString& undo_label);

 private:
  void emitIfChanged(const QString& field_label);
  void showParts();
  void showTableComparison(const std::vector<TableLoad>& both);

  ParamEditor* height_;
  ParamEditor* mass_;
  QComboBox* sex_;
  QComboBox* table_;
  ParamEditor* elbow_;
  ParamEditor* tool_mass_;
  QCheckBox* tool_at_hand_;
  ParamEditor* tool_distance_;
  ParamEditor* task_angle_;
  PartsEditor* parts_;
  QLabel* tables_;
  QLabel* message_;
  WearerSpec last_wearer_;
  LoadCase base_load_;  ///< what setValues() gave: the fields the panel does not show
  LoadCase last_load_;
};

}  // namespace exo::widgets
