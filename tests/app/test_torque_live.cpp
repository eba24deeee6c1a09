// Issue 11, "see what an edit does": the torque view while an engineer works in it. A slider's
// drag is live and one undo step with ghosts of the earlier shapes; the readout under the mouse;
// zoom, pan and reset; every motorised level at once; a legend whose entries stay apart.

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QSignalSpy>
#include <QSlider>
#include <QTabWidget>
#include <QUndoStack>
#include <QValueAxis>
#include <QWheelEvent>
#include <cmath>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/table_comparison.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/mechanism_panel.hpp"
#include "exo/widgets/param_editor.hpp"
#include "exo/widgets/param_form.hpp"
#include "exo/widgets/population_panel.hpp"
#include "exo/widgets/wearer_panel.hpp"
#include "main_window.hpp"
#include "qt_test_main.hpp"
#include "studio_document.hpp"

using namespace exo;

namespace {
/// The viewport point of plot value (x, y).
QPoint pointOf(widgets::CurvePlot& plot, double x, double y) {
  const QPointF chart_pos = plot.chart()->mapToPosition(QPointF(x, y), plot.curve("load"));
  return plot.mapFromScene(plot.chart()->mapToScene(chart_pos));
}

/// Drags `slider` from its position through `steps` positions, as a mouse drag would: pressed,
/// moved, released (QAbstractSlider emits sliderPressed/Released from setSliderDown).
void drag(QSlider* slider, int steps, int by) {
  slider->setSliderDown(true);
  for (int i = 0; i < steps; ++i) slider->setSliderPosition(slider->sliderPosition() + by);
  slider->setSliderDown(false);
}

bool selectPreset(studio::MainWindow& w, const QString& name) {
  auto* box = w.mechanismPanel()->findChild<QComboBox*>("preset");
  const int i = box->findData(name);
  if (i < 0) return false;
  box->setCurrentIndex(i);
  return true;
}
}  // namespace

class TestTorqueLive : public QObject {
  Q_OBJECT
 private slots:
  void aDragIsLiveAndOneUndoStepWithGhosts() {
    studio::MainWindow w;
    w.selectView("torque");
    w.show();
    auto* doc = w.document();
    QSlider* beta = w.mechanismPanel()->form()->slider("beta");
    QVERIFY(beta);
    const double beta_before = w.mechanismPanel()->form()->editor("beta")->valueSi();
    const int steps_before = doc->undoStack()->count();
    const QList<QPointF> assist_before = w.plot()->curve("assist")->points();
    // The curve follows while the slider is held: after the first move the plot has changed.
    beta->setSliderDown(true);
    beta->setSliderPosition(beta->sliderPosition() + 10);  // 0.5 deg per position
    QVERIFY(w.plot()->curve("assist")->points() != assist_before);
    for (int i = 0; i < 5; ++i) beta->setSliderPosition(beta->sliderPosition() + 4);
    beta->setSliderDown(false);
    // Six changes, one undo step, named by the field.
    QCOMPARE(doc->undoStack()->count(), steps_before + 1);
    QVERIFY2(doc->undoStack()->undoText().contains("β") ||
                 doc->undoStack()->undoText().contains("angle"),
             qPrintable(doc->undoStack()->undoText()));
    const double beta_after = w.mechanismPanel()->form()->editor("beta")->valueSi();
    QVERIFY(beta_after > beta_before);
    // Ghosts: the last four earlier shapes, newest first and most opaque, one legend entry.
    const QList<QLineSeries*> ghosts = w.plot()->ghosts("assist");
    QCOMPARE(ghosts.size(), 4);
    QVERIFY(ghosts[0]->pen().color().alphaF() > ghosts[3]->pen().color().alphaF());
    QVERIFY(ghosts[0]->points() != w.plot()->curve("assist")->points());
    int ghost_entries = 0;
    for (QLegendMarker* m : w.plot()->chart()->legend()->markers())
      if (m->series()->objectName().endsWith("_ghost") && !m->label().isEmpty()) ++ghost_entries;
    QCOMPARE(ghost_entries, 1);  // the assist's (the load's ghosts have none)
    // A second drag of the same field is a second step: drags never merge with each other.
    drag(beta, 3, 4);
    QCOMPARE(doc->undoStack()->count(), steps_before + 2);
    doc->undoStack()->undo();
    QCOMPARE(w.mechanismPanel()->form()->editor("beta")->valueSi(), beta_after);
    doc->undoStack()->undo();
    QCOMPARE(w.mechanismPanel()->form()->editor("beta")->valueSi(), beta_before);
    QCOMPARE(w.plot()->curve("assist")->points(), assist_before);
    // Another device: the old shapes mean nothing there.
    QVERIFY(selectPreset(w, "spring_cam"));
    QVERIFY(w.plot()->ghosts("assist").isEmpty());
  }

  void theSliderSetsValuesOnTheFieldsSteps() {
    studio::MainWindow w;
    QSlider* k = w.mechanismPanel()->form()->slider("k");
    widgets::ParamEditor* field = w.mechanismPanel()->form()->editor("k");
    drag(k, 1, 7);
    const ParamMeta& m = field->meta();
    const double steps = (field->valueSi() - m.min_value) / m.step;
    QVERIFY2(std::abs(steps - std::round(steps)) < 1e-9, qPrintable(QString::number(steps)));
    // Typing in the field moves the slider there.
    field->setValue(20.0);  // N/mm
    const double t = (20000.0 - m.min_value) / (m.max_value - m.min_value);
    QVERIFY(std::abs(k->value() - t * k->maximum()) <= 0.5);
  }

  void theReadoutFollowsTheMouse() {
    studio::MainWindow w;
    w.selectView("torque");
    w.resize(1366, 768);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    widgets::CurvePlot* plot = w.plot();
    QVERIFY(plot->isInteractive());
    QSignalSpy moved(plot, &widgets::CurvePlot::cursorMoved);
    QTest::mouseMove(plot->viewport(), pointOf(*plot, 90.0, 5.0));
    QVERIFY(!moved.isEmpty());
    // Within a pixel of the plot area (the readout is where the mouse is).
    const double px_deg = 180.0 / plot->chart()->plotArea().width();
    QVERIFY2(std::abs(plot->cursorX() - 90.0) <= px_deg,
             qPrintable(QString::number(plot->cursorX())));
    // What it says is the core's load and the assist at that angle.
    plot->setCursorX(90.0);
    const double load = calcLoadTorque(makeWearer(w.document()->wearer()), w.document()->loadCase(),
                                       degToRad(90.0));
    const QString text = plot->readoutText();
    QVERIFY2(text.contains("θ = 90.0°"), qPrintable(text));
    QVERIFY2(text.contains(QString("Load %1 N·m").arg(load, 0, 'f', 2)), qPrintable(text));
    const auto& m = w.document()->mechanismResult();
    const double assist = m.torque_Nm[180];  // 90 deg on the 0.5 deg grid
    QVERIFY2(text.contains(QString("Assist %1 N·m").arg(assist, 0, 'f', 2)), qPrintable(text));
    QVERIFY2(text.contains(QString("%1 % of the load").arg(100.0 * assist / load, 0, 'f', 0)),
             qPrintable(text));
    auto* label = plot->findChild<QLabel*>("readout");
    QVERIFY(label && label->isVisible());
    plot->setCursorX(std::nan(""));
    QVERIFY(!label->isVisible());
  }

  void zoomPanAndResetKeepTheirRangeWhileCurvesChange() {
    studio::MainWindow w;
    w.selectView("torque");
    w.resize(1366, 768);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    widgets::CurvePlot* plot = w.plot();
    const double y_max = plot->axisY()->max();
    plot->zoomAbout(90.0, 5.0, 0.5);
    QVERIFY(plot->isZoomed());
    QCOMPARE(plot->axisX()->min(), 45.0);
    QCOMPARE(plot->axisX()->max(), 135.0);
    plot->pan(10.0, 0.0);
    QCOMPARE(plot->axisX()->min(), 55.0);
    // An edit redraws the curves but leaves the user's zoom.
    w.mechanismPanel()->form()->editor("k")->setValue(20.0);
    QCOMPARE(plot->axisX()->min(), 55.0);
    // The wheel zooms about the mouse: one notch in keeps the point under it in place.
    const QPoint at = pointOf(*plot, 100.0, 5.0);
    QWheelEvent wheel(at, plot->viewport()->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(plot->viewport(), &wheel);
    QVERIFY(plot->axisX()->max() - plot->axisX()->min() < 90.0 * 0.9);
    QVERIFY(plot->axisX()->min() < 100.0 && plot->axisX()->max() > 100.0);
    // Reset: the context menu's action, also Home and a double-click.
    auto* reset = plot->findChild<QAction*>("reset_zoom");
    QVERIFY(reset && plot->actions().contains(reset));
    reset->trigger();
    QVERIFY(!plot->isZoomed());
    QCOMPARE(plot->axisX()->min(), 0.0);
    QCOMPARE(plot->axisX()->max(), 180.0);
    QVERIFY(plot->axisY()->max() >= y_max * 0.5);
    plot->zoomAbout(90.0, 5.0, 0.5);
    QTest::mouseDClick(plot->viewport(), Qt::LeftButton, {}, pointOf(*plot, 90.0, 5.0));
    QVERIFY(!plot->isZoomed());
  }

  void theMotorisedDeviceShowsEveryLevelAndTheFreeMode() {
    studio::MainWindow w;
    w.selectView("torque");
    QVERIFY(selectPreset(w, "motorised_hit_sase"));
    widgets::CurvePlot* plot = w.plot();
    const torque::ParamValues values = w.document()->mechanismValues();
    const int chosen = static_cast<int>(values[torque::motorised_param::kLevel]);
    QCOMPARE(chosen, 1);
    QVERIFY2(plot->curve("assist")->name().contains("level 1"),
             qPrintable(plot->curve("assist")->name()));
    QVERIFY(!plot->curve("level_1"));  // the chosen level is the thick assist curve
    const auto mech = torque::makeMechanism("motorised");
    for (int level : {0, 2, 3}) {
      QLineSeries* s = plot->curve(QString("level_%1").arg(level));
      QVERIFY2(s, qPrintable(QString::number(level)));
      QVERIFY(s->pen().widthF() < plot->curve("assist")->pen().widthF());
      torque::ParamValues v = values;
      v[torque::motorised_param::kLevel] = level;
      const torque::Curve c = mech->calcCurve(v, {degToRad(90.0), degToRad(120.0)});
      QVERIFY(c.valid());
      QVERIFY(std::abs(plot->valueAt(s->objectName(), 90.0) - c.torque_Nm[0]) < 1e-9);
      QVERIFY(std::abs(plot->valueAt(s->objectName(), 120.0) - c.torque_Nm[1]) < 1e-9);
    }
    QCOMPARE(plot->valueAt("level_0", 120.0), 0.0);  // free mode: the wire is slack
    // Level 3 chosen: level 1 is drawn thin, level 3 is the assist.
    w.mechanismPanel()->form()->editor("level")->setValue(3.0);
    QVERIFY(plot->curve("level_1"));
    QVERIFY(!plot->curve("level_3"));
    QVERIFY(plot->curve("assist")->name().contains("level 3"));
    // A device without levels leaves none behind.
    QVERIFY(selectPreset(w, "pulley_hit_pose"));
    for (int level = 0; level <= 3; ++level) QVERIFY(!plot->curve(QString("level_%1").arg(level)));
  }

  void theWearerPanelShowsWhatTheOtherSegmentTableWouldGive() {
    studio::MainWindow w;
    w.selectView("torque");
    const QString text = w.wearerPanel()->tableComparison()->text();
    const auto both = compareSegmentTables(w.document()->wearer(), w.document()->loadCase());
    for (const TableLoad& t : both)
      QVERIFY2(text.contains(QString("%1 N·m").arg(t.load_90_Nm, 0, 'f', 2)), qPrintable(text));
    QVERIFY2(text.contains("<b>Winter</b>"), qPrintable(text));  // the project's table
    QVERIFY(text.contains("<b>10.30 N·m</b>"));
    // Choosing de Leva moves the bold, and the numbers stay.
    auto* table = w.wearerPanel()->findChild<QComboBox*>("table");
    table->setCurrentIndex(table->findData("deleva"));
    const QString after = w.wearerPanel()->tableComparison()->text();
    QVERIFY2(after.contains("<b>de Leva</b>") && !after.contains("<b>Winter</b>"),
             qPrintable(after));
    QVERIFY(after.contains("10.30 N·m"));
  }

  // In the population view at 1366 x 768 the refusal under a grid step was one line short, cut
  // at the top and the bottom: the message gets the height of its text at the field's width.
  void aRefusalInTheNarrowPopulationFormShowsAllItsLines() {
    studio::MainWindow w;
    w.resize(1366, 768);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.selectView("fits"));
    auto* step = w.populationPanel()->findChild<widgets::ParamEditor*>("height_step_m");
    QVERIFY(step);
    step->setFocus();
    step->selectAll();
    QTest::keyClicks(step, "0.3");
    QTest::keyClick(step, Qt::Key_Return);
    QLabel* message = step->messageLabel();
    QTRY_VERIFY(message->isVisible());
    QTRY_VERIFY2(message->height() >= message->heightForWidth(message->width()),
                 qPrintable(QString("%1 px for %2 px of text")
                                .arg(message->height())
                                .arg(message->heightForWidth(message->width()))));
  }

  void theWindowFitsA1366By768ScreenOnEveryViewAndDevice() {
    // The report: the motorised preset and the Controller view widened the window to
    // 1732 px. Every view with every device must fit a 1366 x 768 laptop (its panels scroll).
    studio::MainWindow w;
    w.resize(1366, 768);
    w.show();
    const QStringList presets{"pulley_hit_pose", "motorised_hit_sase", "spring_cam"};
    for (const QString& preset : presets) {
      QVERIFY(selectPreset(w, preset));
      for (const QString& view : studio::MainWindow::viewNames()) {
        QVERIFY(w.selectView(view));
        QApplication::processEvents();
        const QSize min = w.minimumSizeHint().expandedTo(w.minimumSize());
        QVERIFY2(
            min.width() <= 1366 && min.height() <= 768,
            qPrintable(
                QString("%1 on %2: %3 x %4").arg(preset, view).arg(min.width()).arg(min.height())));
        QVERIFY2(w.width() <= 1366,
                 qPrintable(QString("%1 on %2: %3").arg(preset, view).arg(w.width())));
      }
    }
  }

  void theLegendTellsEveryCurveAndMarkerApart() {
    studio::MainWindow w;
    w.selectView("torque");
    widgets::CurvePlot* plot = w.plot();
    QCOMPARE(plot->chart()->legend()->markerShape(), QLegend::MarkerShapeFromSeries);
    // One colour, three things: line, dashed line, circle; the other colour: line, triangle.
    QCOMPARE(plot->curve("load")->pen().color(), plot->curve("load_half")->pen().color());
    QVERIFY(plot->curve("load")->pen().style() != plot->curve("load_half")->pen().style());
    QCOMPARE(plot->marker("load_peak")->markerShape(), QScatterSeries::MarkerShapeCircle);
    QCOMPARE(plot->marker("target")->markerShape(), QScatterSeries::MarkerShapeRectangle);
    QCOMPARE(plot->marker("pata")->markerShape(), QScatterSeries::MarkerShapeTriangle);
  }
};

EXO_QTEST_MAIN(TestTorqueLive)
#include "test_torque_live.moc"
