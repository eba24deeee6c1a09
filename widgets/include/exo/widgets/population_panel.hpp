#pragma once
// "Who this setting fits": for the project's torque generator as it is set, the assist at the
// task angle as a fraction of each wearer's load over a grid of wearers (stature 1.50-2.00 m by
// body mass 45-120 kg, both sexes), the cells inside the chosen band marked, the project's own
// wearer circled (core/torque population, SPEC 4 and issue 3). The task angle, the posture and
// the tool are the project's load case (setInputs: one task for every page, D-ONE-10); the band
// is edited by editors generated from torque::populationParams(), the grid's steps from
// torque::populationGridParams() (down to 1 mm by 0.1 kg: 752 502 wearers). A grid of more than
// kPopulationInlineCells wearers is computed on a LongTask, with progress and Cancel
// (docs/decisions.md D-TASK-4).

#include <QImage>
#include <QWidget>
#include <memory>
#include <optional>
#include <string>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/population.hpp"

class QLabel;

namespace exo::widgets {

class LongTask;
class ParamForm;

/// Most wearers computed on the UI thread (about 5 ms in a Release build; D-TASK-4).
inline constexpr std::size_t kPopulationInlineCells = 20000;

/// The grid itself: one block per sex, rows of stature (tallest on top), columns of mass.
class PopulationMap : public QWidget {
  Q_OBJECT
 public:
  explicit PopulationMap(QWidget* parent = nullptr);
  /// Shows `result` (nullptr: nothing to show) and circles `wearer` when it lies on the grid.
  void setResult(const torque::PopulationResult* result, const torque::PopulationGrid& grid,
                 std::optional<WearerSpec> wearer);
  /// Where cell `index` of the result (its order) is drawn, in widget pixels.
  QRect cellRect(std::size_t index) const;
  /// The cell under `at` (widget pixels), or -1.
  long cellAt(QPoint at) const;
  /// The fill of a cell: green inside the band, blue below it, orange above it.
  static QColor cellColor(const torque::PopulationCell& cell, double band_lo, double band_hi);
  QSize minimumSizeHint() const override {
    return {260, 360};
  }  ///< fits beside the form at 1366 px

 protected:
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* event) override;  ///< a tooltip per cell: wearer, load and fraction

 private:
  QRect blockRect(std::size_t sex_index) const;
  std::size_t perSex() const;

  const torque::PopulationResult* result_ = nullptr;
  std::vector<QImage> images_;  ///< one pixel per cell and sex, made once per result
  torque::PopulationGrid grid_;
  std::optional<WearerSpec> wearer_;
};

class PopulationPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PopulationPanel(QWidget* parent = nullptr);

  ParamForm* form() const { return form_; }
  /// The grid's steps (populationGridParams() order).
  ParamForm* gridForm() const { return grid_form_; }
  PopulationMap* map() const { return map_; }
  /// Runs a grid of more than kPopulationInlineCells wearers.
  LongTask* task() const { return task_; }
  QLabel* summary() const { return summary_; }
  /// The last result, or nullptr when the inputs were rejected (summary() says why), while a
  /// large grid is being computed and after it was cancelled.
  const torque::PopulationResult* result() const { return result_ ? &*result_ : nullptr; }

  /// The setting to judge: a makeMechanism id (empty: none) and its values (SI); `name` is shown.
  void setDevice(const QString& name, const std::string& mechanism_id, torque::ParamValues values);
  /// The project's wearer (circled) and the task's posture and tool, the same for every wearer.
  void setWearer(const WearerSpec& wearer, const LoadCase& load);
  /// setWearer and setDevice at once: one recompute when any of them changed, none otherwise.
  void setInputs(const WearerSpec& wearer, const LoadCase& load, const QString& name,
                 const std::string& mechanism_id, torque::ParamValues values);

 private:
  void recompute();
  void present(torque::PopulationResult result);
  void showError(const QString& text);

  ParamForm* form_;
  ParamForm* grid_form_;
  LongTask* task_;
  PopulationMap* map_;
  QLabel* summary_;
  QString device_name_;
  std::string mechanism_id_;
  std::unique_ptr<torque::Mechanism> mechanism_;
  torque::ParamValues values_;
  WearerSpec wearer_;
  LoadCase load_;
  torque::PopulationGrid grid_;
  std::optional<torque::PopulationResult> result_;
  unsigned generation_ = 0;  ///< counts recompute(): a large grid's result lands only if current
};

}  // namespace exo::widgets
