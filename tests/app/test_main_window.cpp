// The studio window on its built-in default wearer, driven through its real widgets.

#include <QLabel>
#include <QLineSeries>
#include <QScatterSeries>
#include <QSignalSpy>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/units.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/param_editor.hpp"
#include "exo/widgets/wearer_panel.hpp"
#include "main_window.hpp"
#include "qt_test_main.hpp"
#include "studio_document.hpp"

using namespace exo;

namespace {
double maxY(const QLineSeries* s) {
  double m = -1e9;
  for (const QPointF& p : s->points()) m = std::max(m, p.y());
  return m;
}
}  // namespace

class TestStudio : public QObject {
  Q_OBJECT
 private slots:
  void startsOnTheDefaultWearerWithItsLoadCurve() {
    studio::MainWindow w;
    w.show();
    const QLineSeries* load = w.plot()->curve("load");
    QVERIFY(load);
    QCOMPARE(load->count(), 361);  // 0-180 deg in 0.5 deg steps
    // 1.75 m, 70 kg, Winter: tau_load(90) = 10.30 N m.
    QVERIFY(qAbs(maxY(load) - 10.30) < 0.005);
    QVERIFY(w.summary()->text().contains("10.30 N·m"));
    QVERIFY(w.summary()->text().contains("5.15 N·m"));  // device target
    QCOMPARE(w.plot()->marker("target")->at(0).x(), 90.0);
  }

  void editingTheWeightUpdatesPlotAndSummary() {
    studio::MainWindow w;
    w.show();
    QSignalSpy spy(w.document(), &studio::StudioDocument::changed);
    auto* mass = w.wearerPanel()->findChild<widgets::ParamEditor*>("mass_kg");
    auto* height = w.wearerPanel()->findChild<widgets::ParamEditor*>("height_m");
    height->setValue(1.75);
    mass->setValue(85.0);
    QCOMPARE(spy.count(), 1);
    const double expected = calcLoadTorque(makeWearer({1.75, 85.0}), {}, kPi / 2);
    QVERIFY(qAbs(maxY(w.plot()->curve("load")) - expected) < 1e-6);
    // SPEC table III row 1: tau_d = 6.30 N m for 85 kg, 1.75 m (we give 6.25, within 2 %).
    QVERIFY(w.summary()->text().contains("6.25 N·m"));
  }

  void bendingTheElbowMovesThePeakEarlier() {
    studio::MainWindow w;
    auto* elbow = w.wearerPanel()->findChild<widgets::ParamEditor*>("elbow_flexion");
    elbow->setValue(90.0);
    const QScatterSeries* peak = w.plot()->marker("load_peak");
    QVERIFY(peak->at(0).x() < 80.0);
  }

  void aRejectedInputIsShownAndThePlotKeepsTheLastValidCurve() {
    studio::MainWindow w;
    w.show();
    auto* panel = w.wearerPanel();
    panel->findChild<widgets::ParamEditor*>("height_m")->setValue(1.20);
    const double before = maxY(w.plot()->curve("load"));
    // 0.45 m is past the elbow of a 1.20 m wearer (upper arm 0.22 m): rejected by the core.
    panel->findChild<widgets::ParamEditor*>("device_distance_m")->setValue(0.45);
    panel->findChild<widgets::ParamEditor*>("device_mass_kg")->setValue(0.5);
    auto* message = panel->findChild<QLabel*>("message");
    QVERIFY(message->isVisible());
    QVERIFY(message->text().contains("device_distance_m"));
    QCOMPARE(maxY(w.plot()->curve("load")), before);
  }

  void aWearerOutsideTheFitRangeGetsAWarningNotAnError() {
    studio::MainWindow w;
    w.show();
    w.wearerPanel()->findChild<widgets::ParamEditor*>("height_m")->setValue(1.95);
    auto* message = w.wearerPanel()->findChild<QLabel*>("message");
    QVERIFY(message->isVisible());
    QVERIFY(message->text().contains("fit range"));
    QVERIFY(qAbs(maxY(w.plot()->curve("load")) -
                 calcLoadTorque(makeWearer({1.95, 70.0}), {}, kPi / 2)) < 1e-6);
  }
};

EXO_QTEST_MAIN(TestStudio)
#include "test_main_window.moc"
