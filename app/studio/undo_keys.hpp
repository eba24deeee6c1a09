#pragma once
// Ctrl+Z and Ctrl+Shift+Z (QKeySequence::Undo, Redo) reach the document's undo stack whatever
// field has the focus (issue 11: a focused spin box's own undo took them, although Edit showed
// "Undo Change Pulley 3 angle"). One application-level event filter does it for every editor of
// the window: a field asks for the key first (QEvent::ShortcutOverride) and this answers no, so
// the Edit menu's shortcut runs. While a field holds typing not yet committed, its own undo takes
// that typing back first; dialogs keep their fields' own undo (D-SAFE-6). Ctrl+E (a line edit's
// end of line on X11) is the window's export in the same way.

#include <QObject>

class QWidget;

namespace exo::studio {

class DocumentUndoKeys : public QObject {
 public:
  /// Installs itself on the application for the editors inside `window` (its parent).
  explicit DocumentUndoKeys(QWidget* window);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QWidget* window_;
};

}  // namespace exo::studio
