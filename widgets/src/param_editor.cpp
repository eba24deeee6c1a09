#include "exo/widgets/param_editor.hpp"

#include <QKeyEvent>
#include <QLineEdit>
#include <algorithm>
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
  exact_si_ = meta_.default_value;
  last_si_ = exact_si_;
  connect(this, &QDoubleSpinBox::valueChanged, this, [this] {
    if (!setting_) exact_si_ = meta_.unit.fromDisplay(value());  // typed, arrows, wheel
    const double si = exact_si_;
    if (si == last_si_) return;
    last_si_ = si;
    emit valueSiChanged(si);
  });
}

bool ParamEditor::event(QEvent* event) {
  // The field's own text undo only while something typed is not yet committed; otherwise undo
  // and redo go to the window's actions (the document's undo stack), which the focused spin
  // box would take for its line edit.
  if (event->type() == QEvent::ShortcutOverride) {
    auto* key = static_cast<QKeyEvent*>(event);
    const bool history = key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo);
    if (history && cleanText() == textFromValue(value())) {
      event->ignore();
      return true;
    }
  }
  return QDoubleSpinBox::event(event);
}

double ParamEditor::valueSi() const {
  return exact_si_;
}

void ParamEditor::setValueSi(double value_si) {
  const double clamped = std::clamp(value_si, meta_.min_value, meta_.max_value);
  setting_ = true;
  exact_si_ = clamped;
  const double shown_before = value();
  setValue(meta_.unit.toDisplay(clamped));
  setting_ = false;
  // The spin box says nothing when the rounded display does not change; the value may have.
  if (value() == shown_before && !signalsBlocked() && clamped != last_si_) {
    last_si_ = clamped;
    emit valueSiChanged(clamped);
  }
  last_si_ = exact_si_;  // also when signals are blocked, so the next real edit is compared right
}

}  // namespace exo::widgets
