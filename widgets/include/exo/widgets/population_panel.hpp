#pragma once
// "Who this setting fits": for the project's torque generator as it is set, the assist at the
// task angle as a fraction of each wearer's load over a grid of wearers (stature 1.50-2.00 m by
// body mass 45-120 kg, both sexes), the cells inside the chosen band marked, the project's own
// wearer circled (core/torque population, SPEC 4 and issue 3). The task angle and the band are
// editors generated from torque::populationParams().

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

class ParamForm;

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
  /// The fill of a cell: green inside the band, blue below it, orange above it.
  static QColor cellColor(const torque::PopulationCell& cell, double band_lo, double band_hi);
  QSize minimumSizeHint() const override { return {420, 420}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* event) override;  ///< a tooltip per cell: wearer, load and fraction

 private:
  QRect blockRect(std::size_t sex_index) const;

  const torque::PopulationResult* result_ = nullptr;
  torque::PopulationGrid grid_;
  std::optional<WearerSpec> wearer_;
};

class PopulationPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PopulationPanel(QWidget* parent = nullptr);

  ParamForm* form() const { return form_; }
  PopulationMap* map() const { return map_; }
  QLabel* summary() const { return summary_; }
  /// The last result, or nullptr when the inputs were rejected (summary() says why).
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

  ParamForm* form_;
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
};

}  // namespace exo::widgets
