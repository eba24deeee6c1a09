#include "exo/widgets/param_editor.hpp"

#include <cmath>

namespace exo::widgets {

ParamEditor::ParamEditor(ParamMeta meta, QWidget* parent)
    : QDoubleSpinBox(parent), meta_(std::move(meta)) {
  setObjectName(QString::fromStdString(meta_.key));
  setDecimals(meta_.decimals);
  setRange(meta_.unit.toDisplay(meta_.min_value), meta_.unit.toDisplay(meta_.max_value));
  setSingleStep(meta_.unit.toDisplay(meta_.step));
  if (!meta_.unit.symbol.empty()) setSuffix(" " + QString::fromStdString(meta_.unit.symbol));
  setKeyboardTracking(false);  // recompute on Enter / focus out / arrows, not on every digit
  setAccelerated(true);
  setToolTip(QString::fromStdString(meta_.description + " (" + meta_.symbol + ")"));
  setValue(meta_.unit.toDisplay(meta_.default_value));
  last_si_ = valueSi();
  connect(this, &QDoubleSpinBox::valueChanged, this, [this] {
    const double si = valueSi();
    if (si == last_si_) return;
    last_si_ = si;
    emit valueSiChanged(si);
  });
}

double ParamEditor::valueSi() const { return meta_.unit.fromDisplay(value()); }

void ParamEditor::setValueSi(double value_si) {
  setValue(meta_.unit.toDisplay(value_si));
  last_si_ = valueSi();  // also when signals are blocked, so the next real edit is compared right
}

}  // namespace exo::widgets
