#include "exo/widgets/file_problem.hpp"

#include <QMessageBox>

namespace exo::widgets {

FileProblemText splitFileProblem(const QString& message) {
  const QString whole = message.trimmed();
  const qsizetype line_end = whole.indexOf('\n');
  FileProblemText out;
  out.text = whole.left(line_end).trimmed();  // left(-1) is the whole text
  if (line_end >= 0) out.details = whole.mid(line_end + 1).trimmed();
  // One line with the parser's text in it: the words before it are the summary (D-BAD-UI-5).
  const qsizetype tag = out.text.indexOf("[json.exception");
  if (tag > 0) {
    const QString parser = out.text.mid(tag).trimmed();
    out.details = out.details.isEmpty() ? parser : parser + "\n" + out.details;
    out.text = out.text.left(tag).trimmed();
    if (out.text.endsWith(':')) out.text.chop(1);
  }
  return out;
}

QMessageBox* showFileProblem(QWidget* parent, const QString& title, const QString& message) {
  const FileProblemText parts = splitFileProblem(message);
  auto* box = new QMessageBox(QMessageBox::Warning, title, parts.text, QMessageBox::Ok, parent);
  box->setObjectName("file_problem");
  if (!parts.details.isEmpty()) box->setDetailedText(parts.details);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // window-modal, returns at once: nothing waits on it (tests, --screenshot)
  return box;
}

}  // namespace exo::widgets
