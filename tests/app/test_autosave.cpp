// Issue 11, "keep work safe": a real studio (the exostudio binary, a child process) with unsaved
// edits is killed with SIGKILL; the next studio offers its autosave back, the recovered project
// holds the edits, and the user's file is as it was.

#include <QDir>
#include <QFile>
#include <QLockFile>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <functional>

#include "autosave.hpp"
#include "exo/common/atomic_file.hpp"
#include "main_window.hpp"
#include "qt_test_main.hpp"
#include "studio_document.hpp"

using namespace exo;

namespace {
// The real studio's data location under `data_home` (the names main.cpp sets), for this
// process too, while a test runs; everything is put back on destruction.
class RealDataLocation {
 public:
  explicit RealDataLocation(const QString& data_home)
      : org_(QCoreApplication::organizationName()),
        app_(QCoreApplication::applicationName()),
        old_home_(qgetenv("XDG_DATA_HOME")) {
    QStandardPaths::setTestModeEnabled(false);
    QCoreApplication::setOrganizationName("ExoStudio");
    QCoreApplication::setApplicationName("Exo Studio");
    qputenv("XDG_DATA_HOME", data_home.toLocal8Bit());
  }
  ~RealDataLocation() {
    if (old_home_.isEmpty())
      qunsetenv("XDG_DATA_HOME");
    else
      qputenv("XDG_DATA_HOME", old_home_);
    QCoreApplication::setOrganizationName(org_);
    QCoreApplication::setApplicationName(app_);
    QStandardPaths::setTestModeEnabled(true);
  }

 private:
  QString org_, app_;
  QByteArray old_home_;
};

QStringList autosavesIn(const QString& dir) {
  return QDir(dir).entryList({"*.autosave"}, QDir::Files);
}

// Answers the recovery box with the button named `answer` once it shows; what it said is kept.
struct PromptAnswer {
  QString text;
  int shown = 0;
};
void answerPrompts(const QString& answer, PromptAnswer* out) {
  auto* timer = new QTimer;
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, [timer, answer, out] {
    for (QWidget* w : QApplication::topLevelWidgets()) {
      auto* box = qobject_cast<QMessageBox*>(w);
      if (!box || box->objectName() != "recovery_prompt" || !box->isVisible()) continue;
      out->text = box->text() + "\n" + box->informativeText();
      ++out->shown;
      if (auto* b = box->findChild<QPushButton*>(answer)) b->click();
      timer->deleteLater();  // one box answered
      return;
    }
  });
  timer->start();
}
}  // namespace

class TestAutosave : public QObject {
  Q_OBJECT
 private slots:
  void aKilledStudiosEditsComeBackAndTheFileIsUntouched() {  // issue 11
    QTemporaryDir root;
    const QString user_file = root.filePath("wearer.exoproj");
    {
      studio::MainWindow w;
      QString error;
      QVERIFY2(w.document()->save(user_file, &error), qPrintable(error));
    }
    const std::string on_disk = readFile(user_file.toStdString());

    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_DATA_HOME", root.filePath("data"));
    env.insert("XDG_CONFIG_HOME", root.filePath("config"));
    env.insert("QT_QPA_PLATFORM", "offscreen");
    env.insert("EXOSTUDIO_AUTOSAVE_SECONDS", "0.2");
    QProcess child;
    child.setProcessEnvironment(env);
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(EXOSTUDIO_BIN, {"--view", "torque", "--edit", "wearer.mass_kg=83", "--edit",
                                "mechanism.params.beta=0.2", user_file});
    QVERIFY(child.waitForStarted(30000));
    const QString dir = root.filePath("data") + "/ExoStudio/Exo Studio/autosave";
    QTRY_VERIFY_WITH_TIMEOUT(!autosavesIn(dir).isEmpty(), 60000);

    RealDataLocation location(root.filePath("data"));
    QCOMPARE(studio::Autosaver::directory(), dir);
    {  // a second studio while the first still runs: it does not take the running one's work
      studio::StudioDocument doc;
      studio::Autosaver other(&doc);
      QVERIFY(other.findOrphans().empty());
    }
    child.kill();  // SIGKILL: no destructor, no clean exit
    QVERIFY(child.waitForFinished(30000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);
    QCOMPARE(autosavesIn(dir).size(), 1);
    const QString orphan = dir + "/" + autosavesIn(dir).front();

    studio::MainWindow w;
    PromptAnswer answer;
    answerPrompts("recover", &answer);
    QVERIFY(w.offerRecovery());
    QCOMPARE(answer.shown, 1);
    QVERIFY2(answer.text.contains("83.0 kg"), qPrintable(answer.text));
    QVERIFY2(answer.text.contains(user_file), qPrintable(answer.text));
    QVERIFY2(answer.text.contains("Written:"), qPrintable(answer.text));
    QVERIFY2(answer.text.contains("pulley_hit_pose"), qPrintable(answer.text));
    QCOMPARE(w.document()->wearer().mass_kg, 83.0);
    QCOMPARE(w.document()->project().mechanism->params.at("beta"), 0.2);
    QVERIFY(w.document()->isModified());
    QCOMPARE(w.document()->filePath(), user_file);
    QCOMPARE(w.document()->undoStack()->count(), 0);
    QVERIFY(readFile(user_file.toStdString()) == on_disk);  // the user's file is untouched
    // The recovered work is in this studio's autosave; the killed studio's is gone.
    QVERIFY(!QFile::exists(orphan));
    QVERIFY(QFile::exists(w.autosaver()->ownFile()));
    QVERIFY(w.statusBar()->currentMessage().contains("unchanged until you save"));
    // Saving writes the user's file and leaves nothing to recover.
    QString error;
    QVERIFY2(w.document()->save(user_file, &error), qPrintable(error));
    QVERIFY(!QFile::exists(w.autosaver()->ownFile()));
    QVERIFY(readFile(user_file.toStdString()) != on_disk);
    QCOMPARE(project::readProject(user_file.toStdString()).wearer.mass_kg, 83.0);
  }

  void keepForLaterOffersItAgainAndDiscardDeletesIt() {  // issue 11
    QTemporaryDir root;
    RealDataLocation location(root.filePath("data"));
    const QString dir = studio::Autosaver::directory();
    QString left;
    {
      studio::StudioDocument doc;
      studio::Autosaver a(&doc);
      QVERIFY(!a.writeNow());  // nothing changed: nothing written
      QVERIFY(!QFile::exists(a.ownFile()));
      project::Project next = doc.project();
      next.wearer.height_m = 1.62;
      doc.edit(next, "Change Stature");
      QVERIFY(a.writeNow());
      QVERIFY(!a.writeNow());  // unchanged since: not written again
      left = dir + "/left-by-a-crash.autosave";
      QVERIFY(QFile::copy(a.ownFile(), left));  // as a killed studio would leave it
    }
    QCOMPARE(autosavesIn(dir), QStringList{"left-by-a-crash.autosave"});  // clean exit: own gone
    {
      studio::MainWindow w;
      PromptAnswer answer;
      answerPrompts("keep", &answer);
      QVERIFY(!w.offerRecovery());
      QCOMPARE(answer.shown, 1);
      QVERIFY2(answer.text.contains("1.62 m"), qPrintable(answer.text));
      QVERIFY2(answer.text.contains("untitled"), qPrintable(answer.text));
      QCOMPARE(w.document()->wearer().height_m, 1.75);
      QVERIFY(QFile::exists(left));
    }
    {
      studio::MainWindow w;
      PromptAnswer answer;
      answerPrompts("discard", &answer);
      QVERIFY(!w.offerRecovery());
      QCOMPARE(answer.shown, 1);
      QVERIFY(!QFile::exists(left));
    }
    studio::MainWindow w;
    QVERIFY(w.autosaver()->findOrphans().empty());
  }

  void theIntervalComesFromTheEnvironment() {  // issue 11: configurable for tests
    qputenv("EXOSTUDIO_AUTOSAVE_SECONDS", "2.5");
    QCOMPARE(studio::Autosaver::defaultIntervalMs(), 2500);
    qputenv("EXOSTUDIO_AUTOSAVE_SECONDS", "-1");
    QCOMPARE(studio::Autosaver::defaultIntervalMs(), 60000);
    qunsetenv("EXOSTUDIO_AUTOSAVE_SECONDS");
    QCOMPARE(studio::Autosaver::defaultIntervalMs(), 60000);
  }
};

EXO_QTEST_MAIN(TestAutosave)
#include "test_autosave.moc"
