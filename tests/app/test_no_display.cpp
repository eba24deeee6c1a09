// Issue 11: `exostudio --screenshot` with no display falls back to the offscreen platform by
// itself (it aborted with exit 134, "could not connect to display"); a window without a display
// says why instead of aborting.

#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>

#include "qt_test_main.hpp"

namespace {
struct Run {
  int code = -1;
  QProcess::ExitStatus status = QProcess::CrashExit;
  QString err;
};

// The real studio with no display in its environment; `display` set when not null.
Run studio(const QStringList& args, const char* display, const QTemporaryDir& home) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) env.remove(name);
  if (display) env.insert("DISPLAY", display);
  env.insert("XDG_CONFIG_HOME", home.filePath("config"));
  env.insert("XDG_DATA_HOME", home.filePath("data"));
  QProcess p;
  p.setProcessEnvironment(env);
  p.start(EXOSTUDIO_BIN, args);
  Run r;
  if (!p.waitForFinished(60000)) return r;
  r.code = p.exitCode();
  r.status = p.exitStatus();
  r.err = QString::fromLocal8Bit(p.readAllStandardError());
  return r;
}
}  // namespace

class TestNoDisplay : public QObject {
  Q_OBJECT
 private slots:
  void aScreenshotWithoutADisplayIsRenderedOffscreen() {  // issue 11
    QTemporaryDir dir;
    // Unset, and set to a display no server answers at (":97" has no socket).
    for (const char* display : {static_cast<const char*>(nullptr), ":97"}) {
      const QString png = dir.filePath(QString("shot%1.png").arg(display ? "97" : ""));
      const Run r = studio({"--view", "torque", "--screenshot", png}, display, dir);
      QCOMPARE(r.status, QProcess::NormalExit);
      QVERIFY2(r.code == 0, qPrintable(r.err));
      QVERIFY2(r.err.contains("rendered offscreen"), qPrintable(r.err));
      const QImage shot(png);
      QVERIFY(!shot.isNull());
      QVERIFY(shot.width() > 600 && shot.height() > 400);
    }
  }

  void aWindowWithoutADisplaySaysWhyInsteadOfAborting() {  // issue 11
    QTemporaryDir dir;
    const Run r = studio({}, nullptr, dir);
    QCOMPARE(r.status, QProcess::NormalExit);  // not SIGABRT (exit 134)
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("no display") && r.err.contains("--screenshot"), qPrintable(r.err));
  }
};

EXO_QTEST_MAIN(TestNoDisplay)
#include "test_no_display.moc"
