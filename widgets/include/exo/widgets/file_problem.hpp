#pragma once
// How the studio shows a file it could not read (issue 9). The readers' messages put a
// plain-words summary on the first line ("the file is cut off at line 19") and the technical
// details after it (the parser's own text); a person sees the summary, the details are folded
// away behind the box's "Show Details..." (QMessageBox::setDetailedText).

#include <QString>

class QMessageBox;
class QWidget;

namespace exo::widgets {

/// A file problem split for people: `text` is what the box says, `details` what it folds away.
struct FileProblemText {
  QString text;
  QString details;
};

/// Splits `message` at its first line break. A message in one line that carries the JSON
/// parser's own text ("... is not valid JSON: [json.exception.parse_error.101] ...") is split
/// where that text starts (docs/decisions.md D-BAD-UI-5).
FileProblemText splitFileProblem(const QString& message);

/// Shows `message` in a warning box over `parent`, titled `title`: window-modal but never
/// blocking (QDialog::open()), deleted when closed, object name "file_problem". Returns it.
QMessageBox* showFileProblem(QWidget* parent, const QString& title, const QString& message);

}  // namespace exo::widgets
