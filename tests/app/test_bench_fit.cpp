// Issue 11, "fit from the studio": a bench CSV opened in the studio, parameters chosen, fitted
// on a worker thread (the CLI's `fit --data` gives the same values), and the fitted values
// taken into the project as one undo step; Cancel leaves the project as it was.

#include <QLabel>
#include <QLineSeries>
#include <QListWidget>
#include <QPushButton>
#include <QScatterSeries>
#include <QTemporaryDir>
#include <QUndoStack>
#include <cmath>
#include <sstream>

#include "exo/common/atomic_file.hpp"
#include "exo/common/units.hpp"
#include "exo/testing/run_program.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/widgets/bench_fit_panel.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/long_task.hpp"
#include "main_window.hpp"
#include "qt_test_main.hpp"
#include "studio_document.hpp"

using namespace exo;

namespace {
/// A bench curve of the studio's default generator with its spring stiffness at `k`: 10-170 deg
/// every 5 deg, written as the CLI's `fit --data` reads it.
QString writeBench(const QTemporaryDir& dir, const torque::ParamValues& defaults, double k) {
  const auto mech = torque::makeMechanism("pulley");
  torque::ParamValues v = defaults;
  v[mech->indexOf("k")] = k;
  std::vector<double> theta;
  for (int d = 10; d <= 170; d += 5) theta.push_back(degToRad(d));
  const torque::Curve c = mech->calcCurve(v, theta);
  std::ostringstream csv;
  csv.precision(17);
  csv << "angle_deg,torque_Nm\n";
  for (std::size_t i = 0; i < theta.size(); ++i)
    csv << radToDeg(theta[i]) << "," << c.torque_Nm[i] << "\n";
  const QString path = dir.filePath("bench.csv");
  writeFileAtomic(path.toStdString(), csv.str());
  return path;
}
}  // namespace

class TestBenchFit : public QObject {
  Q_OBJECT
 private slots:
  void aBenchCurveIsFittedOffTheUiThreadAndTakenAsOneStep() {
    QTemporaryDir dir;
    studio::MainWindow w;
    QVERIFY(w.selectView("bench"));
    widgets::BenchFitPanel* panel = w.benchFitPanel();
    const torque::ParamValues before = w.document()->mechanismValues();
    const auto mech = torque::makeMechanism("pulley");
    const std::size_t ik = mech->indexOf("k");
    const QString csv = writeBench(dir, before, 15000.0);
    QVERIFY2(panel->openData(csv), qPrintable(panel->message()));
    QVERIFY(panel->plot()->marker("measured"));
    QCOMPARE(panel->plot()->marker("measured")->count(), 33);
    panel->chooseKeys({"k"});
    QCOMPARE(panel->chosenKeys(), std::vector<std::string>{"k"});
    QVERIFY(panel->startFit());
    QVERIFY(panel->task()->busy() || panel->fit());  // on the worker
    QVERIFY(panel->task()->wait());
    QVERIFY2(panel->fit(), qPrintable(panel->message()));
    // The bench was made at k = 15 N/mm: the fit finds it (the model is exact, so to 1e-6).
    QVERIFY2(std::abs(panel->fit()->params[ik] - 15000.0) < 15000.0 * 1e-6,
             qPrintable(QString::number(panel->fit()->params[ik])));
    QVERIFY(panel->fit()->rms_Nm < 1e-6);
    QVERIFY(panel->plot()->curve("fitted"));
    QVERIFY(panel->residualPlot()->marker("residual"));
    for (const QPointF& p : panel->residualPlot()->marker("residual")->points())
      QVERIFY(std::abs(p.y()) < 1e-5);
    QVERIFY2(panel->resultLabel()->text().contains("Fitted: RMS"),
             qPrintable(panel->resultLabel()->text()));
    // The CLI's `fit --data` on the same file gives the same stiffness.
    const nlohmann::json cli =
        testing::runProgramJson(EXOSTUDIO_CLI, {"fit", "--preset", "pulley_hit_pose", "--data",
                                                csv.toStdString(), "--fit", "k", "--json"});
    double cli_k = 0.0;
    for (const auto& p : cli["params"])
      if (p["key"] == "k") cli_k = p["value"].get<double>() * 1000.0;  // N/mm shown
    QVERIFY2(std::abs(cli_k - panel->fit()->params[ik]) < 1e-6 * 15000.0,
             qPrintable(QString::number(cli_k)));
    // Take: one undo step, and undo returns the old stiffness.
    const int steps = w.document()->undoStack()->count();
    QVERIFY(panel->takeButton()->isEnabled());
    QTest::mouseClick(panel->takeButton(), Qt::LeftButton);
    QCOMPARE(w.document()->undoStack()->count(), steps + 1);
    QVERIFY2(w.document()->undoStack()->undoText().contains("bench.csv"),
             qPrintable(w.document()->undoStack()->undoText()));
    QCOMPARE(w.document()->mechanismValues()[ik], panel->fit()->params[ik]);
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->mechanismValues()[ik], before[ik]);
  }

  void aCancelledFitChangesNothing() {
    QTemporaryDir dir;
    studio::MainWindow w;
    widgets::BenchFitPanel* panel = w.benchFitPanel();
    const torque::ParamValues before = w.document()->mechanismValues();
    QVERIFY(panel->openData(writeBench(dir, before, 9000.0)));
    panel->chooseKeys({"k", "li", "beta"});
    QVERIFY(panel->startFit());
    panel->task()->cancel();
    QVERIFY(panel->task()->wait());
    QVERIFY(!panel->fit());
    QVERIFY(!panel->takeButton()->isEnabled());
    QVERIFY2(panel->message().contains("cancelled"), qPrintable(panel->message()));
    QCOMPARE(w.document()->mechanismValues(), before);
    // Bad input: a CSV that is not a bench curve is named with its line.
    const QString junk = dir.filePath("junk.csv");
    writeFileAtomic(junk.toStdString(), "angle_deg,torque_Nm\n90,abc\n");
    QVERIFY(!panel->openData(junk));
    QVERIFY2(panel->message().contains("line 2"), qPrintable(panel->message()));
    // Nothing ticked: refused with a reason, nothing started.
    panel->chooseKeys({});
    QVERIFY(!panel->startFit());
    QVERIFY(!panel->task()->busy());
  }
};

EXO_QTEST_MAIN(TestBenchFit)
#include "test_bench_fit.moc"
