#pragma once
// A spin box generated from a parameter's metadata (exo::ParamMeta): range, step, decimals and
// unit come from the metadata, the value is shown in display units (mm, deg) and read back in
// SI. This is how every numeric editor of the studio is made (one source of truth).

#include <QDoubleSpinBox>

#include "exo/common/param.hpp"

namespace exo::widgets {

class ParamEditor : public QDoubleSpinBox {
  Q_OBJECT
 public:
  explicit ParamEditor(ParamMeta meta, QWidget* parent = nullptr);

  const ParamMeta& meta() const { return meta_; }
  /// The value in SI units, at full precision: a value set by setValueSi() is kept exactly
  /// (the spin box shows it rounded to the metadata's decimals); a value typed by the user is
  /// what the user typed.
  double valueSi() const;
  /// Sets the value from SI units (clamped to the range by the spin box). With signals blocked
  /// it is a silent update: the next change is measured from this value.
  void setValueSi(double value_si);

 signals:
  /// Emitted only when the SI value really changes.
  void valueSiChanged(double value_si);

 protected:
  bool event(QEvent* event) override;

 private:
  ParamMeta meta_;
  double exact_si_;       ///< the value, unrounded
  double last_si_;        ///< the value last announced by valueSiChanged
  bool setting_ = false;  ///< inside setValueSi
};

}  // namespace exo::widgets
