// Issue 11 (D-BENCH-5): the edit-to-repaint timer of `exostudio --measure-latency N` and the
// coalesced summary. No timing threshold here: the figures are measured under Xvfb by hand.
#include <QLabel>
#include <QSignalSpy>
#include <QTest>

#include "coalesced_call.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "latency_probe.hpp"
#include "main_window.hpp"
#include "qt_test_main.hpp"
#include "studio_document.hpp"

using namespace exo;

class TestLatencyProbe : public QObject {
  Q_OBJECT
 private slots:
  void timesEachEditToTheNextPaintOfTheTorquePlot() {
    studio::MainWindow w;
    auto* probe = new studio::LatencyProbe(&w, 3, studio::LatencyProbe::Clock::now());
    QSignalSpy done(probe, &studio::LatencyProbe::finished);
    const int before = w.document()->recomputeCounts().mechanism;
    w.show();
    QVERIFY(done.wait(20000));
    QCOMPARE(done.front().front().toBool(), true);
    QCOMPARE(probe->editMs().size(), std::size_t(3));
    QVERIFY(probe->startupMs() > 0.0);
    for (double ms : probe->editMs()) QVERIFY(ms > 0.0);
    QCOMPARE(w.document()->recomputeCounts().mechanism, before + 3);  // three real edits
    QVERIFY(w.views()->currentWidget()->isAncestorOf(w.plot()));      // on the torque view
  }

  void theReportNamesTheTargets() {
    const QString r = studio::formatLatencyReport(420.0, {5.0, 7.0, 40.0, 6.0}, {1.0, 2.0});
    QVERIFY2(r.contains("420.0 ms (target <= 1000 ms: pass)"), qPrintable(r));
    QVERIFY2(r.contains("median 6.50 ms (target <= 16 ms: pass)"), qPrintable(r));
    QVERIFY2(r.contains("worst 40.00 ms (target <= 33 ms: FAIL)"), qPrintable(r));
  }

  void aBurstOfEditsUpdatesTheSummaryOnceAfterTheLast() {
    int runs = 0;
    QObject owner;
    studio::CoalescedCall call(
        50, [&runs] { ++runs; }, &owner);
    call.request();
    QCOMPARE(runs, 1);  // a single edit: at once
    call.request();
    call.request();
    QCOMPARE(runs, 1);  // a burst: not yet
    QVERIFY(call.pending());
    QTRY_COMPARE(runs, 2);  // once, after the last
    QTest::qWait(80);
    call.request();
    QCOMPARE(runs, 3);  // after a pause: at once again
  }

  void theSummaryFollowsABurstOfEdits() {
    studio::MainWindow w;
    w.selectView("torque");
    w.show();
    studio::StudioDocument* doc = w.document();
    const torque::Preset* preset = doc->currentPreset();
    QVERIFY(preset);
    const std::size_t k = torque::makeMechanism(preset->mechanism)->indexOf("k");
    for (double step : {500.0, 1000.0, 1500.0}) {
      torque::ParamValues v = preset->params;
      v[k] += step;
      doc->edit(doc->withMechanism(*preset, v), "Change Spring stiffness");
    }
    const QString peak =
        QString::number(doc->mechanismResult().metrics.peak.torque_Nm, 'f', 2) + " N·m";
    QTRY_VERIFY2(w.summary()->text().contains(peak), qPrintable(w.summary()->text()));
  }
};

EXO_QTEST_MAIN(TestLatencyProbe)
#include "test_latency_probe.moc"
