// Widgets driven for real under the offscreen platform: metadata-generated editors, the wearer
// panel and the curve plot.

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineSeries>
#include <QSignalSpy>
#include <QValueAxis>

#include "exo/common/units.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/param_editor.hpp"
#include "exo/widgets/param_form.hpp"
#include "exo/widgets/population_panel.hpp"
#include "exo/widgets/wearer_panel.hpp"
#include "qt_test_main.hpp"

using namespace exo;
using namespace exo::widgets;

class TestWidgets : public QObject {
  Q_OBJECT
 private slots:
  void editorComesFromMetadataInDisplayUnits() {
    const ParamMeta& elbow = loadCaseParams()[0];  // stored in rad, shown in deg
    ParamEditor e(elbow);
    QCOMPARE(e.objectName(), QString("elbow_flexion_rad"));
    QCOMPARE(e.suffix(), QString(" deg"));
    QCOMPARE(e.maximum(), 150.0);
    QCOMPARE(e.minimum(), 0.0);
    e.setValueSi(degToRad(45.0));
    QCOMPARE(e.value(), 45.0);
    QVERIFY(qAbs(e.valueSi() - degToRad(45.0)) < 1e-12);
    QVERIFY(e.toolTip().contains("Elbow flexion"));
  }

  void editorSignalsOnlyRealChanges() {
    ParamEditor e(wearerParams()[0]);
    QSignalSpy spy(&e, &ParamEditor::valueSiChanged);
    e.setValueSi(1.80);
    QCOMPARE(spy.count(), 1);
    QVERIFY(qAbs(spy.at(0).at(0).toDouble() - 1.80) < 1e-12);
    e.setValueSi(1.80);
    QCOMPARE(spy.count(), 1);
    e.setValueSi(9.0);  // clamped to the metadata maximum 2.30 m
    QCOMPARE(e.value(), 2.30);
  }

  void editorKeepsFullPrecisionOfValuesSetInSi() {
    ParamMeta m{"r", "Cam radius", "r", units::millimetre(), 0.01, 0.005, 0.04, 0.0005, 1, ""};
    ParamEditor e(m);
    QSignalSpy spy(&e, &ParamEditor::valueSiChanged);
    e.setValueSi(0.010539);
    QCOMPARE(e.value(), 10.5);        // shown rounded to 1 decimal
    QCOMPARE(e.valueSi(), 0.010539);  // kept exactly
    QCOMPARE(spy.count(), 1);
    e.setValueSi(0.010541);  // same display, new value: still announced
    QCOMPARE(spy.count(), 2);
    e.setValue(12.0);  // the user types 12 mm
    QCOMPARE(e.valueSi(), 0.012);
    QCOMPARE(spy.count(), 3);
  }

  void panelEmitsOncePerChangeAndReadsBackSi() {
    WearerPanel p;
    QSignalSpy spy(&p, &WearerPanel::edited);
    auto* mass = p.findChild<ParamEditor*>("mass_kg");
    QVERIFY(mass);
    mass->setValue(85.0);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(p.wearerSpec().mass_kg, 85.0);
    p.findChild<QComboBox*>("table")->setCurrentIndex(1);
    QCOMPARE(spy.count(), 2);
    QVERIFY(p.wearerSpec().table == SegmentTableId::DeLeva1996);
    auto* elbow = p.findChild<ParamEditor*>("elbow_flexion_rad");
    elbow->setValue(30.0);
    QCOMPARE(spy.count(), 3);
    QVERIFY(qAbs(p.loadCase().elbow_flexion_rad - degToRad(30.0)) < 1e-12);
  }

  void panelToolDistanceOnlyWhenNotAtTheHand() {
    WearerPanel p;
    auto* at_hand = p.findChild<QCheckBox*>("tool_at_hand");
    auto* dist = p.findChild<ParamEditor*>("tool_distance_m");
    QVERIFY(!dist->isEnabled());
    QVERIFY(!p.loadCase().tool_distance_m.has_value());
    at_hand->setChecked(false);
    QVERIFY(dist->isEnabled());
    QVERIFY(p.loadCase().tool_distance_m.has_value());
  }

  void setValuesIsSilentAndShowsTheValues() {
    WearerPanel p;
    QSignalSpy spy(&p, &WearerPanel::edited);
    LoadCase l;
    l.tool_mass_kg = 2.0;
    l.tool_distance_m = 0.6;
    p.setValues({1.65, 60.0, Sex::Female, SegmentTableId::DeLeva1996}, l);
    QCOMPARE(spy.count(), 0);
    QVERIFY(p.wearerSpec() == (WearerSpec{1.65, 60.0, Sex::Female, SegmentTableId::DeLeva1996}));
    QVERIFY(p.loadCase() == l);
  }

  void panelEditsOnlyTheFieldsItShowsAndNamesTheUndoStep() {
    // A project's task with two named device parts: the panel shows the first; an edit of
    // another field keeps both as they are, an edit of the part's mass changes only that.
    WearerPanel p;
    LoadCase l;
    l.device_masses = {{"cuff", 0.08, 0.13}, {"arm link", 0.12, 0.2}};
    p.setValues({}, l);
    QSignalSpy spy(&p, &WearerPanel::edited);
    p.findChild<ParamEditor*>("height_m")->setValue(1.62);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(0).toString(), QString("Change Stature"));
    QVERIFY(p.loadCase() == l);
    p.findChild<ParamEditor*>("device_mass_kg")->setValue(0.1);
    QCOMPARE(spy.count(), 2);
    QCOMPARE(spy.at(1).at(0).toString(), QString("Change Device part mass"));
    LoadCase expected = l;
    expected.device_masses[0].mass_kg = 0.1;
    QVERIFY(p.loadCase() == expected);
    QVERIFY(p.findChild<QLabel*>("device_parts")->text().contains("arm link"));
    // The task angle is part of the task.
    p.findChild<ParamEditor*>("task_angle_rad")->setValue(110.0);
    QCOMPARE(spy.count(), 3);
    QVERIFY(qAbs(p.loadCase().task_angle_rad - degToRad(110.0)) < 1e-12);
  }

  void formIsGeneratedFromMetadataAndSilentUpdatesDoNotHideLaterEdits() {
    ParamForm form(wearerParams());
    QCOMPARE(form.values().size(), wearerParams().size());
    QVERIFY(form.editor("height_m"));
    QVERIFY(!form.editor("nope"));
    QSignalSpy spy(&form, &ParamForm::changed);
    form.setValues({1.80, 80.0});
    QCOMPARE(spy.count(), 0);
    QCOMPARE(form.values(), (std::vector<double>{1.80, 80.0}));
    form.editor("height_m")->setValue(1.75);  // back to the old default: a real change
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(0).toInt(), 0);
  }

  void plotReplacesCurvesByIdAndScalesTheAxis() {
    CurvePlot plot;
    std::vector<double> x{0, 90, 180}, y{0, 10.3, 0};
    plot.setCurve("load", "Arm load", x, y, QPen(Qt::blue));
    QCOMPARE(plot.curve("load")->count(), 3);
    QCOMPARE(plot.curve("load")->at(1), QPointF(90, 10.3));
    QCOMPARE(plot.axisY()->max(), 15.0);  // 1.1 * 10.3 = 11.33, rounded to nice ticks 0, 5, 10, 15
    QCOMPARE(plot.axisY()->min(), 0.0);
    QCOMPARE(plot.axisX()->titleText(), QString("Shoulder flexion θ (deg)"));
    QVERIFY(plot.axisY()->titleText().contains("N·m"));
    plot.setCurve("load", "Arm load", {0, 180}, {0, 0}, QPen(Qt::blue));
    QCOMPARE(plot.curve("load")->count(), 2);
    plot.removeCurve("load");
    QVERIFY(!plot.curve("load"));
  }
  void populationPanelShowsWhoTheSettingFits() {
    PopulationPanel panel;
    panel.resize(1000, 600);
    const auto mech = torque::makeMechanism("pulley");
    const torque::ParamValues values = mech->defaults();
    const WearerSpec wearer{1.75, 70.0, Sex::Male, SegmentTableId::Winter2009};
    panel.setWearer(wearer, {});
    panel.setDevice("pulley_hit_pose", "pulley", values);
    const torque::PopulationResult* r = panel.result();
    QVERIFY(r);
    // The same numbers as the core for the same inputs (task 110 deg, band 30-70 %).
    const torque::PopulationResult expected =
        torque::calcPopulation(*mech, values, degToRad(110.0), torque::PopulationGrid{}, 0.3, 0.7);
    QCOMPARE(r->cells.size(), expected.cells.size());
    QCOMPARE(r->inside_count, expected.inside_count);
    QVERIFY2(panel.summary()->text().contains(
                 QString("%1 of %2 (").arg(expected.inside_count).arg(expected.cells.size())),
             qPrintable(panel.summary()->text()));
    // What the map shows: each cell's fill is its class (inside green, below blue, above orange).
    const QImage shot = panel.map()->grab().toImage();
    int checked = 0;
    for (std::size_t i = 0; i < r->cells.size(); i += 7) {
      const QRect cell = panel.map()->cellRect(i);
      QVERIFY(panel.map()->rect().contains(cell));
      const QColor seen =
          shot.pixelColor(cell.left() + 1, cell.top() + 1);  // corner: clear of the text
      QCOMPARE(seen, PopulationMap::cellColor(r->cells[i], r->band_lo, r->band_hi));
      ++checked;
    }
    QVERIFY(checked > 40);
    // A narrower band fits fewer wearers; an inverted band is refused with the range named.
    panel.form()->editor("band_hi")->setValue(40.0);  // per cent
    QVERIFY(panel.result());
    QVERIFY(panel.result()->inside_count < expected.inside_count);
    panel.form()->editor("band_lo")->setValue(60.0);
    QVERIFY(!panel.result());
    QVERIFY2(panel.summary()->text().contains("band_hi_percent"),
             qPrintable(panel.summary()->text()));
    // No generator: nothing is drawn and the panel says so.
    panel.setDevice({}, {}, {});
    QVERIFY(!panel.result());
    QVERIFY(panel.summary()->text().contains("No torque generator"));
  }
};

EXO_QTEST_MAIN(TestWidgets)
#include "test_widgets.moc"
