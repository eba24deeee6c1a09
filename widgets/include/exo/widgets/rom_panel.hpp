#pragma once
// The range-of-motion view: the exoskeleton's shoulder design (pitch phi, offsets d_v and d_b,
// sleeve distances, arm clearance; editors from core/rom's metadata), the simulated envelope
// max theta_s,user(theta_h,user) and the simulated ranges beside the ranges measured in seeds
// 001 and 000 (SPEC 5), and the torque-side limits on the same result: where the chosen torque
// generator gives no torque and the 170 deg safety limit, both as the wearer's elevation.
// Recomputed on every change (a 181 x 181 map takes about 2 ms).

#include <QWidget>
#include <optional>
#include <vector>

#include "exo/torque/metrics.hpp"

#include "exo/rom/design.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/rom_map.hpp"
#include "exo/rom/torque_limits.hpp"

#include <vector>

class QLabel;

namespace exo::widgets {

class CurvePlot;
class ParamForm;

class RomPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RomPanel(QWidget* parent = nullptr);

  ParamForm* form() const { return form_; }
  CurvePlot* plot() const { return plot_; }
  QLabel* summary() const { return summary_; }
  rom::RomDesign design() const;
  /// Shows `design` (SI) without emitting edited().
  void setDesign(const rom::RomDesign& design);
  /// The chosen torque generator's zones over the exoskeleton's sagittal angle (core/torque's
  /// classification; the no-assist ones are shown); `valid` false when there is no valid
  /// mechanism. Only the summary changes: the ROM map depends on the design alone.
  void setTorqueZones(const QString& name, std::vector<torque::Zone> zones, bool valid);

 signals:
  /// The user changed design field `index` (romDesignParams() order); the view has recomputed.
  void edited(int index);

 private:
  void recompute();      // the map, ranges and safety check of the design, then the summary
  void updateSummary();  // the summary only
  QString torqueLimitsHtml(const rom::RomDesign& d, const rom::SafetyCheck& safety);

  ParamForm* form_;
  CurvePlot* plot_;
  QLabel* summary_;
  rom::RomMap map_;  ///< reused storage (calcRomMapInto)
  std::optional<rom::RomRanges> ranges_;  ///< of the shown design (empty: input error)
  QString design_error_;
  QString torque_name_;
  std::vector<torque::Zone> torque_zones_;
  bool torque_valid_ = false;
};

}  // namespace exo::widgets
