#pragma once
// A view's inline message line (issue 11: routine warnings inline, not in modal boxes): red for
// an error, amber for a warning, hidden when empty.

#include <QLabel>
#include <QString>

namespace exo::widgets {

inline void showMessageLine(QLabel* line, const QString& text, bool error) {
  line->setStyleSheet(error ? "color: #b00020;" : "color: #8a5a00;");
  line->setText(text);
  line->setVisible(!text.isEmpty());
}

/// What the line says, empty when hidden (also before the view is first shown).
inline QString messageLineText(const QLabel* line) {
  return line->isHidden() ? QString() : line->text();
}

}  // namespace exo::widgets
