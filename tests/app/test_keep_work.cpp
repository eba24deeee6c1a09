// Issue 11, "keep work safe": a prompt before unsaved changes are lost, File > Open Recent, the
// window's size and docks remembered, and an older project file migrated with a word inline.

#include <QAbstractButton>
#include <QAction>
#include <QDockWidget>
#include <QFile>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <cmath>
#include <nlohmann/json.hpp>

#include "exo/common/atomic_file.hpp"
#include "exo/project/project_file.hpp"
#include "exo/widgets/mechanism_panel.hpp"
#include "exo/widgets/param_editor.hpp"
#include "exo/widgets/param_form.hpp"
#include "exo/widgets/wearer_panel.hpp"
#include "main_window.hpp"
#include "qt_test_main.hpp"
#include "recent_files.hpp"
#include "studio_document.hpp"

using namespace exo;

namespace {
// Answers the next message box named `name` with `button`; `seen` counts the boxes answered.
void answerBox(const QString& name, QMessageBox::StandardButton button, int* seen) {
  auto* timer = new QTimer;
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, [=] {
    for (QWidget* w : QApplication::topLevelWidgets()) {
      auto* box = qobject_cast<QMessageBox*>(w);
      if (!box || box->objectName() != name || !box->isVisible()) continue;
      ++*seen;
      box->button(button)->click();
      timer->deleteLater();
      return;
    }
  });
  timer->start();
}

void changeMass(studio::StudioDocument* doc, double kg) {
  project::Project next = doc->project();
  next.wearer.mass_kg = kg;
  doc->edit(next, "Change Body mass");
}

QAction* fileAction(studio::MainWindow& w, const QString& text) {
  for (QAction* a : w.menuBar()->actions().front()->menu()->actions())
    if (a->text() == text) return a;
  return nullptr;
}
}  // namespace

class TestKeepWork : public QObject {
  Q_OBJECT
 private slots:
  void init() { QSettings().clear(); }

  void closingNewAndOpenAskBeforeUnsavedChangesGo() {  // issue 11
    studio::MainWindow w;
    w.show();
    QVERIFY(w.close());  // nothing changed: no question
    w.show();
    changeMass(w.document(), 81.0);
    int seen = 0;
    answerBox("unsaved_changes", QMessageBox::Cancel, &seen);
    QVERIFY(!w.close());
    QCOMPARE(seen, 1);
    QVERIFY(w.isVisible());
    answerBox("unsaved_changes", QMessageBox::Cancel, &seen);
    fileAction(w, "&New")->trigger();
    QCOMPARE(seen, 2);
    QCOMPARE(w.document()->wearer().mass_kg, 81.0);  // Cancel kept the project
    answerBox("unsaved_changes", QMessageBox::Discard, &seen);
    fileAction(w, "&New")->trigger();
    QCOMPARE(seen, 3);
    QCOMPARE(w.document()->wearer().mass_kg, 70.0);
    QVERIFY(!w.document()->isModified());
  }

  void openRecentListsTheLastProjectsAndDropsAMissingOne() {  // issue 11
    QTemporaryDir dir;
    const QString a = dir.filePath("a.exoproj"), b = dir.filePath("b.exoproj");
    studio::MainWindow w;
    QString error;
    QVERIFY(w.document()->save(a, &error));
    QVERIFY(w.document()->save(b, &error));
    QVERIFY(w.openFile(a));
    QVERIFY(w.openFile(b));
    QCOMPARE(studio::RecentFiles::list(), (QStringList{b, a}));
    auto* menu = w.findChild<QMenu*>("recent_menu");
    QVERIFY(menu);
    emit menu->aboutToShow();
    QStringList shown;
    QAction* open_a = nullptr;
    for (QAction* act : menu->actions()) {
      if (!act->data().toString().isEmpty()) shown << act->data().toString();
      if (act->data().toString() == a) open_a = act;
    }
    QCOMPARE(shown, (QStringList{b, a}));
    QVERIFY(QFile::remove(a));
    open_a->trigger();
    QCOMPARE(w.document()->filePath(), b);  // nothing opened
    QVERIFY2(w.statusBar()->currentMessage().contains("no longer there"),
             qPrintable(w.statusBar()->currentMessage()));
    QCOMPARE(studio::RecentFiles::list(), QStringList{b});
    for (int i = 0; i < 12; ++i) studio::RecentFiles::add(dir.filePath(QString("p%1").arg(i)));
    QCOMPARE(studio::RecentFiles::list().size(), studio::RecentFiles::kMax);
  }

  void theWindowComesBackAsItWasLeft() {  // issue 11
    QSize left;
    {
      studio::MainWindow w;
      w.selectView("torque");
      w.show();
      auto* wearer = w.findChild<QDockWidget*>("wearer_dock");
      w.addDockWidget(Qt::RightDockWidgetArea, wearer);  // the user moved it to the right
      w.resize(1300, 720);
      QTRY_COMPARE(w.size(), QSize(1300, 720));
      left = w.size();
      QVERIFY(w.close());
    }
    studio::MainWindow w;
    w.restoreLayout();
    w.selectView("torque");
    w.show();
    QCOMPARE(w.size(), left);
    QCOMPARE(w.dockWidgetArea(w.findChild<QDockWidget*>("wearer_dock")), Qt::RightDockWidgetArea);
    QVERIFY(w.findChild<QDockWidget*>("wearer_dock")->isVisible());
    w.selectView("fit");  // the fitting page still hides the docks
    QVERIFY(!w.findChild<QDockWidget*>("wearer_dock")->isVisible());
  }

  void ctrlZInAFocusedFieldUndoesTheDocument() {  // issue 11: the field's own undo ate it
    studio::MainWindow w;
    w.selectView("torque");
    w.show();
    QApplication::setActiveWindow(&w);
    QVERIFY(QTest::qWaitForWindowActive(&w));
    widgets::ParamEditor* beta = w.mechanismPanel()->form()->editor("beta");
    QVERIFY(beta);
    beta->setFocus();
    QTRY_VERIFY(beta->hasFocus());
    beta->selectAll();
    QTest::keyClicks(beta, "12");
    QTest::keyClick(beta, Qt::Key_Return);  // committed: one undoable step
    QUndoStack* undo = w.document()->undoStack();
    QCOMPARE(undo->count(), 1);
    QVERIFY2(undo->undoText().contains("Pulley 3 angle"), qPrintable(undo->undoText()));
    QVERIFY(qAbs(w.document()->project().mechanism->params.at("beta") - 12 * M_PI / 180) < 1e-9);
    QVERIFY(beta->hasFocus());
    QTest::keyClick(beta, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(undo->index(), 0);  // the document's undo, not the field's
    QCOMPARE(w.document()->project().mechanism->params.at("beta"), 0.0);
    QCOMPARE(beta->valueSi(), 0.0);  // the field shows the document
    QTest::keyClick(beta, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(undo->index(), 1);
    QVERIFY(qAbs(w.document()->project().mechanism->params.at("beta") - 12 * M_PI / 180) < 1e-9);
    // The same for a field of the other dock.
    auto* mass = w.wearerPanel()->findChild<widgets::ParamEditor*>("mass_kg");
    mass->setFocus();
    QTRY_VERIFY(mass->hasFocus());
    QTest::keyClick(mass, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(undo->index(), 0);
    // Typing not committed yet: the field's own undo takes the typing back, the document stays.
    beta->setFocus();
    QTRY_VERIFY(beta->hasFocus());
    beta->selectAll();
    QTest::keyClicks(beta, "15");
    QTest::keyClick(beta, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(undo->index(), 0);
    QCOMPARE(undo->count(), 1);
    QVERIFY2(!beta->text().startsWith("15"), qPrintable(beta->text()));
    // A plain line edit of the window (the report's name on the fitting page) alike.
    w.selectView("fit");
    auto* label = w.findChild<QLineEdit*>("fit_label");
    QVERIFY(label);
    undo->redo();
    QCOMPARE(undo->index(), 1);
    label->setFocus();
    QTRY_VERIFY(label->hasFocus());
    QTest::keyClick(label, Qt::Key_Z, Qt::ControlModifier);  // nothing typed: the document's
    QCOMPARE(undo->index(), 0);
    QTest::keyClicks(label, "Anna");
    QTest::keyClick(label, Qt::Key_Z, Qt::ControlModifier);  // the typing first
    QCOMPARE(label->text(), QString());
    QCOMPARE(undo->index(), 0);
  }

  void anOlderProjectIsMigratedAndSaysSoInline() {  // issue 11
    QTemporaryDir dir;
    const QString path = dir.filePath("old.exoproj");
    nlohmann::json j = nlohmann::json::parse(project::formatProject(project::Project{}));
    j["task"].erase("task_angle_rad");  // as the first studios wrote it
    j.erase("rom_design");
    writeFileAtomic(path.toStdString(), j.dump(2));
    const std::string before = readFile(path.toStdString());
    studio::MainWindow w;
    w.show();
    QVERIFY(w.openFile(path));
    const QString msg = w.statusBar()->currentMessage();
    QVERIFY2(msg.contains("older Exo Studio") && msg.contains("task angle") &&
                 msg.contains("range-of-motion design"),
             qPrintable(msg));
    for (QWidget* top : QApplication::topLevelWidgets())  // no box for a routine note
      QVERIFY(!qobject_cast<QMessageBox*>(top) || !top->isVisible());
    QVERIFY(w.document()->isModified());  // saving writes the current layout
    QVERIFY(readFile(path.toStdString()) == before);
    QString error;
    QVERIFY(w.document()->save(path, &error));
    QVERIFY(!w.document()->isModified());
    QVERIFY(project::readProjectSalvaged(path.toStdString()).migrated.empty());
  }
};

EXO_QTEST_MAIN(TestKeepWork)
#include "test_keep_work.moc"
