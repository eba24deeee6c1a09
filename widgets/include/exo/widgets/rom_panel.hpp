#pragma once
// The range-of-motion view: the exoskeleton's shoulder design (pitch phi, offsets d_v and d_b,
// sleeve distances, arm clearance; editors from core/rom's metadata), the simulated envelope
// max theta_s,user(theta_h,user) and the simulated ranges beside the ranges measured in seeds
// 001 and 000 (SPEC 5), and the torque-side limits on the same result: where the chosen torque
// generator gives no torque and the 170 deg safety limit, both as the wearer's elevation.
// Recomputed on every change (a 181 x 181 map takes about 2 ms). A "Map step" other than the
// document's 1 deg (0.25-10 deg, core/rom's metadata) is computed here on a LongTask, with
// progress and Cancel, from the same design: the 1 deg map shows at once and the finer one
// replaces it when it is done (docs/decisions.md D-ROM-13).

#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "exo/project/project_file.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/rom_map.hpp"
#include "exo/rom/torque_limits.hpp"

#include "exo/common/csv.hpp"
#include "exo/rom/design.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/rom_map.hpp"
#include "exo/rom/torque_limits.hpp"

#include <vector>

class QLabel;

namespace exo::widgets {

class CurvePlot;
class LongTask;
class ParamForm;

class RomPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RomPanel(QWidget* parent = nullptr);

  ParamForm* form() const { return form_; }
  /// The map step (romMapStepParam()).
  ParamForm* stepForm() const { return step_form_; }
  /// Computes a map at a step other than 1 deg.
  LongTask* task() const { return task_; }
  /// The step of the map on the plot now (rad); 0 before the first result or after an error.
  double shownStepRad() const { return shown_step_rad_; }
  CurvePlot* plot() const { return plot_; }
  QLabel* summary() const { return summary_; }
  rom::RomDesign design() const;
  /// Shows `design` (SI) without emitting edited().
  void setDesign(const rom::RomDesign& design);
  /// Draws a ROM result (the studio's document computes it only when the design changed);
  /// `error` non-empty: the design is invalid and the others are not drawn.
  void setRomResult(const rom::RomMap& map, const rom::RomRanges& ranges,
                    const rom::SafetyCheck& safety, const std::string& error);
  /// The chosen torque generator's no-assist zones at the wearer's elevation; `valid` false
  /// when there is no valid mechanism. Only the summary changes.
  void setTorqueLimits(const QString& name, std::vector<rom::ZeroTorqueZone> zones, bool valid);

  /// `project` with the shoulder structure the panel shows.
  project::Project applyTo(project::Project project) const;

 signals:
  /// The user changed a design field; `undo_label` names it ("Change phi").
  void edited(const QString& undo_label);

 private:
  void updateSummary();
  void showMap(const rom::RomMap& map);
  void refine();  ///< the map at the chosen step, when it is not the document's 1 deg
  QString torqueLimitsHtml(const rom::SafetyCheck& safety) const;

  ParamForm* form_;
  ParamForm* step_form_;
  LongTask* task_;
  CurvePlot* plot_;
  QLabel* summary_;
  // What the summary shows of the last ROM result (the map itself is only drawn).
  bool have_result_ = false;
  QString rom_error_;
  rom::RomRanges ranges_;
  rom::SafetyCheck safety_;
  double free_fraction_ = 0.0;
  QString torque_name_;
  std::vector<rom::ZeroTorqueZone> torque_zones_;
  bool torque_valid_ = false;
  std::optional<CsvTable> envelope_;  ///< the plot's data as `rom --csv` writes it
  double shown_step_rad_ = 0.0;
  double doc_step_rad_ = 0.0;  ///< the step of the document's map (1 deg)
  unsigned generation_ = 0;    ///< counts results: a finer map lands only on its own design
};

}  // namespace exo::widgets
