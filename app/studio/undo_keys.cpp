#include "undo_keys.hpp"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QSpinBox>
#include <QWidget>

namespace exo::studio {

namespace {
// Typed text not committed yet: then the field's own undo takes the typing back first.
bool typing(QObject* w) {
  if (auto* d = qobject_cast<QDoubleSpinBox*>(w))
    return d->cleanText() != d->textFromValue(d->value());
  if (auto* s = qobject_cast<QSpinBox*>(w))  // QSpinBox's textFromValue is protected
    return s->cleanText().remove(s->locale().groupSeparator()) != QString::number(s->value());
  if (auto* e = qobject_cast<QLineEdit*>(w)) return e->isModified() && e->isUndoAvailable();
  return false;
}
}  // namespace

DocumentUndoKeys::DocumentUndoKeys(QWidget* window) : QObject(window), window_(window) {
  qApp->installEventFilter(this);  // removed when this object goes with the window
}

bool DocumentUndoKeys::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::ShortcutOverride) return false;
  auto* key = static_cast<QKeyEvent*>(event);
  auto* widget = qobject_cast<QWidget*>(watched);
  if (!widget || widget->window() != window_) return false;  // a dialog's field keeps its keys
  // Ctrl+E is a line edit's "end of line" on X11: the window's export takes it (issue 21; the
  // export first commits what is typed, or says why it cannot).
  if (key->keyCombination() == QKeyCombination(Qt::ControlModifier, Qt::Key_E)) {
    key->ignore();
    return true;
  }
  if (!key->matches(QKeySequence::Undo) && !key->matches(QKeySequence::Redo)) return false;
  if (typing(widget)) return false;
  key->ignore();  // not overridden: the window's Undo / Redo shortcut takes the key
  return true;
}

}  // namespace exo::studio
