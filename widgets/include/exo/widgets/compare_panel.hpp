#pragma once
// The Compare view (issue 11): this project beside another configuration — a preset on this
// wearer, another project file, or a device file read as the project fields it stores. The
// two sides' loads and assists overlaid, their metrics in two columns, and their differences by
// meaning (project::diffProjects), each with a button that takes the other side's value into
// this project (one undo step: edited(), then the document asks applyTo()).

#include <QString>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "exo/project/project_diff.hpp"
#include "exo/project/results.hpp"
#include "exo/torque/preset.hpp"

class QComboBox;
class QLabel;
class QTableWidget;

namespace exo::widgets {

class CurvePlot;

class ComparePanel : public QWidget {
  Q_OBJECT
 public:
  /// `presets`: the installed presets (kept by pointer: must outlive the panel).
  explicit ComparePanel(const std::vector<torque::Preset>* presets, QWidget* parent = nullptr);
  ~ComparePanel() override;

  /// This project (the document's), refreshed after every edit.
  void setProject(const project::Project& project);
  /// The other side: `project` named `name` ("preset spring_cam", "other.exoproj"; the
  /// metrics column's heading), `detail` said after it in the view's heading.
  void setOther(const project::Project& project, const QString& name,
                const QString& detail = QString());
  /// The other side from a preset: this project with that preset's generator.
  bool compareWithPreset(const std::string& name);
  /// The other side from a file: a project (.exoproj) or a device file (anything else that
  /// reads as one). False, with the reason in message(), when it is neither.
  bool openOther(const QString& path);

  const std::vector<project::ProjectChange>& changes() const { return changes_; }
  /// Takes change `row` of changes() across: emits edited (applyTo gives the project with it).
  void takeChange(int row);
  QString message() const;
  CurvePlot* plot() const { return plot_; }
  QTableWidget* diffTable() const { return diff_; }
  QTableWidget* metricsTable() const { return metrics_; }
  QString otherName() const { return other_name_; }

  /// `project` with the value last taken from the other side (Take).
  project::Project applyTo(project::Project project) const;

 signals:
  /// The user took one value from the other side; `what` names it for undo.
  void edited(const QString& what);

 private:
  void refresh();
  void showMessage(const QString& text, bool error);
  void fillMetrics();
  void fillDiff();

  const std::vector<torque::Preset>* presets_;
  project::Project mine_;
  std::optional<project::Project> other_;
  std::string taken_path_;  ///< the change last taken (applyTo)
  QString other_name_;
  QString other_detail_;
  std::unique_ptr<project::Results> mine_results_, other_results_;
  std::vector<project::ProjectChange> changes_;
  QComboBox* preset_box_;
  QLabel* message_;
  QLabel* heading_;
  CurvePlot* plot_;
  QTableWidget* metrics_;
  QTableWidget* diff_;
};

}  // namespace exo::widgets
