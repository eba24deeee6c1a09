#pragma once
// The range-of-motion view: the exoskeleton's shoulder design (pitch phi, offsets d_v and d_b,
// sleeve distances, arm clearance; editors from core/rom's metadata), the simulated envelope
// max theta_s,user(theta_h,user) and the simulated ranges beside the ranges measured in seeds
// 001 and 000 (SPEC 5). Recomputed on every change (a 181 x 181 map takes about 2 ms).

#include <QWidget>

#include "exo/rom/design.hpp"
#include "exo/rom/rom_map.hpp"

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

 signals:
  /// The user changed design field `index` (romDesignParams() order); the view has recomputed.
  void edited(int index);

 private:
  void recompute();

  ParamForm* form_;
  CurvePlot* plot_;
  QLabel* summary_;
  rom::RomMap map_;  ///< reused storage (calcRomMapInto)
};

}  // namespace exo::widgets
