// The measurement view driven through its real widgets, on photos and a video that the core
// renders at known angles (synthetic_view): the labels, the overlay, the plot and the manual
// three-point fallback against the known truth.

#include <QAreaSeries>
#include <QComboBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QRegularExpression>
#include <QScatterSeries>
#include <QSpinBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QValueAxis>
#include <cmath>

#include <QElapsedTimer>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>

#include "exo/common/units.hpp"
#include "exo/imaging/synthetic_view.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/long_task.hpp"
#include "exo/widgets/marker_setup_form.hpp"
#include "exo/widgets/measure_image_view.hpp"
#include "exo/widgets/measure_panel.hpp"
#include "exo/widgets/param_editor.hpp"
#include "main_window.hpp"
#include "qt_test_main.hpp"

using namespace exo;
using namespace exo::imaging;
using widgets::MeasurePanel;

namespace {

// The number shown after `prefix` (e.g. "Shoulder flexion: <b>90.0°"), NaN when there is none.
double degreesAfter(const QString& text, const QString& prefix) {
  const QRegularExpression re(QRegularExpression::escape(prefix) + R"(.*?(-?\d+\.\d+)°)");
  const auto m = re.match(text);
  return m.hasMatch() ? m.captured(1).toDouble() : std::nan("");
}

SyntheticScene smallScene() {
  return makeSmallScene();
}  // 40 px markers

QString writePhoto(const QTemporaryDir& dir, const QString& name, const SyntheticScene& scene,
                   double shoulder_deg, double elbow_deg) {
  const QString path = dir.filePath(name);
  writeSyntheticPhoto(path.toStdString(), scene, {degToRad(shoulder_deg), degToRad(elbow_deg)});
  return path;
}

QPointF rotated(QPointF v, double a) {
  return {v.x() * std::cos(a) - v.y() * std::sin(a), v.x() * std::sin(a) + v.y() * std::cos(a)};
}

double angleBetweenDeg(QPointF a, QPointF b) {
  return radToDeg(
      std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y())));
}

}  // namespace

class TestMeasureView : public QObject {
  Q_OBJECT
 private slots:
  void aPhotoAtKnownAnglesShowsThemWithinOneDegree() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    MeasurePanel panel;
    panel.resize(1200, 800);
    panel.show();
    struct Case {
      double shoulder, elbow;
      Facing facing;
    };
    for (const Case c : {Case{90.0, 30.0, Facing::Right}, Case{150.0, 60.0, Facing::Right},
                         Case{35.0, 75.0, Facing::Left}}) {
      SyntheticScene scene;  // the default 1280 x 960 demo view
      scene.setup.facing = c.facing;
      const QString path = writePhoto(dir, "p.png", scene, c.shoulder, c.elbow);
      panel.setupForm()->facingBox()->setCurrentIndex(c.facing == Facing::Right ? 0 : 1);
      QVERIFY2(panel.measureNow(path), qPrintable(panel.message()));
      // Issue 4: within 1 deg on clean images (the label rounds to 0.1 deg).
      QVERIFY(std::abs(degreesAfter(panel.shoulderLabel()->text(), "Shoulder flexion") -
                       c.shoulder) < 1.0);
      QVERIFY(std::abs(degreesAfter(panel.elbowLabel()->text(), "Elbow flexion") - c.elbow) < 1.0);
      QVERIFY(panel.message().isEmpty());

      // The overlay: three markers where the scene put them, and arcs that end on the distal
      // segment's axis. 1.5 px: ArUco's contour corners (no sub-pixel refinement) sit up to
      // about a pixel off on anti-aliased edges, plus half a pixel between the edge and the
      // pixel-centre conventions; shown at less than 1 screen px per image px, below a pixel.
      const auto* view = panel.imageView();
      QCOMPARE(view->image().width(), 1280);
      QCOMPARE(view->markers().size(), std::size_t{3});
      double worst_corner = 0.0;
      const auto truth =
          calcSyntheticMarkerCorners(scene, {degToRad(c.shoulder), degToRad(c.elbow)});
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t k = 0; k < 4; ++k) {
          const QPointF d = view->markers()[i].corners[k] - QPointF(truth[i][k].x, truth[i][k].y);
          worst_corner = std::max(worst_corner, std::hypot(d.x(), d.y()));
          QVERIFY2(std::hypot(d.x(), d.y()) < 1.5,
                   qPrintable(QString("marker %1 corner %2: (%3, %4) vs (%5, %6)")
                                  .arg(i)
                                  .arg(k)
                                  .arg(view->markers()[i].corners[k].x())
                                  .arg(view->markers()[i].corners[k].y())
                                  .arg(truth[i][k].x)
                                  .arg(truth[i][k].y)));
        }
      qInfo("[overlay] worst marker corner %.2f px", worst_corner);
      QCOMPARE(view->angles().size(), std::size_t{2});
      const auto& shoulder_arc = view->angles()[0];
      const QPointF upper_axis = view->markers()[1].axis;
      const QPointF forearm_axis = view->markers()[2].axis;
      QVERIFY(angleBetweenDeg(rotated(shoulder_arc.from_axis, shoulder_arc.sweep_rad), upper_axis) <
              1.0);
      QVERIFY(angleBetweenDeg(rotated(view->angles()[1].from_axis, view->angles()[1].sweep_rad),
                              forearm_axis) < 1.0);
      QVERIFY(shoulder_arc.text.contains("shoulder"));
    }
  }

  void cancelStopsALongVideoMeasurementWithinAFrame() {
    // The demo clip at the demo scene's size (6 s, 151 frames of 1280 x 960): about 2.5 s of
    // work, which the view does on a worker thread while the UI stays live.
    QTemporaryDir dir;
    const QString path = dir.filePath("long.avi");
    const double fps = 25.0;
    const auto motion = makeDemoMotion(fps, degToRad(160.0), degToRad(95.0));
    writeSyntheticVideo(path.toStdString(), SyntheticScene{}, motion, fps);
    MeasurePanel panel;
    panel.resize(1200, 800);
    panel.show();
    QSignalSpy measured(&panel, &MeasurePanel::measured);
    QVERIFY(panel.openMedia(path));
    QVERIFY(panel.busy());
    QVERIFY(panel.task()->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(panel.task()->fraction() > 0.1, 60000);
    QVERIFY(measured.isEmpty());  // the event loop ran while the worker measured
    // Cancel: the worker stops at its next frame; nothing of the clip lands in the view.
    const double at_click = panel.task()->fraction();
    QElapsedTimer clock;
    clock.start();
    QTest::mouseClick(panel.task()->cancelButton(), Qt::LeftButton);
    QVERIFY(measured.wait(30000));
    const qint64 took_ms = clock.elapsed();
    const double frames_after =
        (panel.task()->fraction() - at_click) * static_cast<double>(motion.size());
    qInfo("Cancel: the worker stopped after %.1f more frames, %lld ms after the click",
          frames_after, static_cast<long long>(took_ms));
    QVERIFY2(frames_after <= 1.0 + 1e-9, qPrintable(QString::number(frames_after)));
    QVERIFY(!panel.busy());
    QVERIFY(!panel.task()->isVisible());
    QVERIFY(!panel.plot()->curve("shoulder"));
    QVERIFY(!panel.taskAngle());
    QVERIFY2(panel.message().contains("cancelled"), qPrintable(panel.message()));
    // And the same file measures in full when asked again.
    QVERIFY2(panel.measureNow(path), qPrintable(panel.message()));
    QCOMPARE(panel.plot()->curve("shoulder")->count(), static_cast<int>(motion.size()));
  }

  void aVideoGivesTheTrajectoryItsMaximumAndTheHeldTaskAngle() {
    QTemporaryDir dir;
    const QString path = dir.filePath("motion.avi");
    const double fps = 25.0, max_deg = 160.0, task_deg = 95.0;
    const auto motion = makeDemoMotion(fps, degToRad(max_deg), degToRad(task_deg));
    writeSyntheticVideo(path.toStdString(), smallScene(), motion, fps);
    MeasurePanel panel;
    panel.resize(1200, 800);
    panel.show();
    QVERIFY2(panel.measureNow(path), qPrintable(panel.message()));
    const QLineSeries* shoulder = panel.plot()->curve("shoulder");
    QVERIFY(shoulder);
    QCOMPARE(shoulder->count(), static_cast<int>(motion.size()));  // 6 s at 25 fps, every frame
    QCOMPARE(panel.plot()->curve("elbow")->count(), static_cast<int>(motion.size()));
    QCOMPARE(shoulder->at(50).x(), 2.0);  // frame 50 at 25 fps
    // The time axis ticks whole seconds (its labels print no decimals).
    const QValueAxis* tx = panel.plot()->axisX();
    QCOMPARE(tx->min(), 0.0);
    QCOMPARE(tx->max(), 6.0);
    QCOMPARE((tx->max() - tx->min()) / (tx->tickCount() - 1), 1.0);
    // Each plotted sample near its true angle: MJPG-compressed 6.7 px cells, 1.5 deg as the
    // core's own video test.
    for (int i = 0; i < shoulder->count(); ++i)
      QVERIFY(std::abs(shoulder->at(i).y() -
                       radToDeg(motion[static_cast<std::size_t>(i)].shoulder_rad)) < 1.5);

    // The known trajectory: maximum 160 deg at 1.5 s; first held 1 s window [3 s, 4 s) at 95 deg
    // (makeDemoMotion's contract). ROM within 1 deg (issue 4), time within 0.1 s (the median
    // filter may pick a neighbouring frame), task within 0.5 deg (mean of 25 frames).
    const QString rom = panel.romLabel()->text();
    QVERIFY2(std::abs(degreesAfter(rom, "Range of motion") - max_deg) < 1.0, qPrintable(rom));
    QVERIFY(std::abs(panel.plot()->marker("rom")->at(0).x() - 1.5) < 0.1);
    QVERIFY(std::abs(panel.plot()->marker("rom")->at(0).y() - max_deg) < 1.0);
    const QString task = panel.taskLabel()->text();
    QVERIFY2(std::abs(degreesAfter(task, "Task angle") - task_deg) < 0.5, qPrintable(task));
    QVERIFY(task.contains("3.00–4.00 s"));
    const QAreaSeries* window = panel.taskWindow();
    QVERIFY(window);
    QCOMPARE(window->upperSeries()->at(0).x(), 3.0);
    QCOMPARE(window->upperSeries()->at(1).x(), 4.0);
    const QLineSeries* task_line = panel.plot()->curve("task");  // the mean over the window
    QCOMPARE(task_line->at(0).x(), 3.0);
    QCOMPARE(task_line->at(1).x(), 4.0);
    QVERIFY(std::abs(task_line->at(0).y() - degreesAfter(task, "Task angle")) <=
            0.05);  // label rounding
    // Beside the design's simulated ROM (default = the chosen design) and HIT-POSE's 164.5 deg.
    const double sim = radToDeg(rom::calcRomRanges(rom::RomDesign{}, {}).sagittal_max.angle_rad);
    QVERIFY2(rom.contains(QString::number(sim, 'f', 1) + "°"), qPrintable(rom));
    QVERIFY(rom.contains("164.5°"));
    rom::RomDesign narrow;
    narrow.phi_rad = 0.0;
    panel.setDesign(narrow);  // a new design updates the comparison, not the measurement
    const double sim0 = radToDeg(rom::calcRomRanges(narrow, {}).sagittal_max.angle_rad);
    QVERIFY(panel.romLabel()->text().contains(QString::number(sim0, 'f', 1) + "°"));
    QVERIFY(std::abs(degreesAfter(panel.romLabel()->text(), "Range of motion") - max_deg) < 1.0);
  }

  void errorsShowTheCoresMessageAndClearTheOldResult() {
    QTemporaryDir dir;
    MeasurePanel panel;
    panel.resize(1200, 800);
    panel.show();
    QVERIFY(panel.measureNow(writePhoto(dir, "good.png", smallScene(), 120.0, 20.0)));
    QVERIFY(std::abs(degreesAfter(panel.shoulderLabel()->text(), "Shoulder flexion") - 120.0) <
            1.0);

    // A photo without markers: the error, no angle, no overlay; the photo stays for picking.
    QImage blank(640, 480, QImage::Format_RGB32);
    blank.fill(QColor(200, 200, 200));
    const QString empty = dir.filePath("empty.png");
    QVERIFY(blank.save(empty));
    QVERIFY(!panel.measureNow(empty));
    QVERIFY(panel.hasError());
    QVERIFY2(panel.message().contains("not found"), qPrintable(panel.message()));
    QVERIFY(panel.message().contains("no marker of the setup"));
    QVERIFY(std::isnan(degreesAfter(panel.shoulderLabel()->text(), "Shoulder flexion")));
    QVERIFY(std::isnan(degreesAfter(panel.elbowLabel()->text(), "Elbow flexion")));
    QVERIFY(panel.imageView()->markers().empty());
    QVERIFY(panel.imageView()->angles().empty());
    QVERIFY(panel.pickButton()->isEnabled());
    QVERIFY(panel.pickLabel()->text().contains("click three points"));

    // An unreadable file: the core's message naming the file; nothing shown at all.
    const QString junk = dir.filePath("junk.png");
    {
      QFile f(junk);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("this is not an image");
    }
    QVERIFY(panel.measureNow(writePhoto(dir, "good.png", smallScene(), 120.0, 20.0)));
    QVERIFY(!panel.measureNow(junk));
    QVERIFY2(panel.message().contains("junk.png"), qPrintable(panel.message()));
    QVERIFY(panel.imageView()->image().isNull());
    QVERIFY(std::isnan(degreesAfter(panel.shoulderLabel()->text(), "Shoulder flexion")));
    QVERIFY(!panel.pickButton()->isEnabled());
    QVERIFY(!panel.measureNow(dir.filePath("missing.png")));
    QVERIFY(!panel.message().isEmpty());

    // One marker missing (the forearm wears id 7): the shoulder is measured, the elbow is not,
    // and the message names the marker; setting the forearm id to 7 measures both.
    SyntheticScene other = smallScene();
    other.setup.ids = {0, 1, 7};
    QVERIFY(panel.measureNow(writePhoto(dir, "id7.png", other, 80.0, 45.0)));
    QVERIFY(std::abs(degreesAfter(panel.shoulderLabel()->text(), "Shoulder flexion") - 80.0) < 1.0);
    QVERIFY(panel.elbowLabel()->text().contains("not measured"));
    QVERIFY2(panel.message().contains("forearm marker (DICT_4X4_50 id 2) not found"),
             qPrintable(panel.message()));
    QVERIFY(panel.message().contains("other ids seen: 7"));
    panel.setupForm()->idBox(MarkedSegment::Forearm)->setValue(7);  // re-measures at once
    QVERIFY(panel.task()->wait());                                  // (on the worker thread)
    QVERIFY(std::abs(degreesAfter(panel.elbowLabel()->text(), "Elbow flexion") - 45.0) < 1.0);
    QVERIFY(panel.message().isEmpty());
    // A repeated id is the core's setup error, and no result is left showing.
    panel.setupForm()->idBox(MarkedSegment::Forearm)->setValue(1);
    QVERIFY(panel.hasError());
    QVERIFY2(panel.message().contains("ids"), qPrintable(panel.message()));
    QVERIFY(std::isnan(degreesAfter(panel.shoulderLabel()->text(), "Shoulder flexion")));
  }

  void threeClickedPointsGiveTheAngleWithinPixelQuantisation() {
    QTemporaryDir dir;
    const SyntheticScene scene;  // 1280 x 960, 800 px/m, facing right, trunk upright
    const double shoulder_deg = 70.0, elbow_deg = 40.0;
    MeasurePanel panel;
    panel.resize(1200, 800);
    panel.show();
    QVERIFY(panel.measureNow(writePhoto(dir, "p.png", scene, shoulder_deg, elbow_deg)));
    widgets::MeasureImageView* view = panel.imageView();
    const double s = view->scale();
    QVERIFY(s > 0.3 && s < 1.0);  // the photo is shown scaled down
    // The joints of the scene (synthetic_view.cpp's geometry): hip straight below the shoulder,
    // elbow along the upper arm turned forward (+x) by the flexion, wrist further by the elbow.
    const double k = scene.px_per_m, a = degToRad(shoulder_deg),
                 b = degToRad(shoulder_deg + elbow_deg);
    const QPointF sh(scene.shoulder_px.x, scene.shoulder_px.y);
    const QPointF hip = sh + QPointF(0.0, k * scene.trunk_m);
    const QPointF elbow = sh + k * scene.upper_arm_m * QPointF(std::sin(a), std::cos(a));
    const QPointF wrist = elbow + k * scene.forearm_m * QPointF(std::sin(b), std::cos(b));

    // Tolerance: a click lands on a whole widget pixel, up to 0.5 px from the exact spot in x
    // and y, i.e. e = 0.5 sqrt(2) / s image px per point. Each ray's direction then errs by at
    // most (e_end + e_vertex) / length, so the angle by 2e / L1 + 2e / L2 (rad); plus 0.05 deg
    // for the label's rounding.
    const double e = 0.5 * std::sqrt(2.0) / s;  // D-STUDIO-MEASURE-4
    auto tolerance = [&](QPointF p, QPointF v, QPointF q) {
      const QPointF d1 = p - v, d2 = q - v;
      return radToDeg(2.0 * e / std::hypot(d1.x(), d1.y()) + 2.0 * e / std::hypot(d2.x(), d2.y())) +
             0.05;
    };
    auto click = [&](QPointF image_px) {
      const QPoint w = view->imageToWidget(image_px).toPoint();  // rounds to the nearest pixel
      QTest::mouseClick(view, Qt::LeftButton, {}, w);
      return w;
    };

    panel.pickJointBox()->setCurrentIndex(0);  // shoulder: hip, shoulder, elbow
    panel.pickButton()->click();
    QVERIFY(view->picking());
    // A click beside the photo (in the letterbox) is ignored.
    QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(1, 1));
    QVERIFY(view->pickedPoints().empty());
    std::vector<QPoint> clicked;
    for (QPointF p : {hip, sh, elbow}) clicked.push_back(click(p));
    QCOMPARE(view->pickedPoints().size(), std::size_t{3});
    for (std::size_t i = 0; i < 3; ++i) {  // the stored points are the clicked pixels' centres
      const QPointF d = view->pickedPoints()[i] - view->widgetToImage(clicked[i]);
      QVERIFY(std::hypot(d.x(), d.y()) < 1e-9);
    }
    const QString text = panel.pickLabel()->text();
    const double tol = tolerance(hip, sh, elbow);
    qInfo("[pick] scale %.3f screen px per image px, tolerance %.2f deg", s, tol);
    QVERIFY(tol < 1.0);  // about 0.9 deg at this scale
    QVERIFY2(std::abs(degreesAfter(text, "Angle at the shoulder") - shoulder_deg) < tol,
             qPrintable(text));
    QVERIFY2(std::abs(degreesAfter(text, "Shoulder flexion") - shoulder_deg) < tol,
             qPrintable(text));

    // The elbow: a fourth click starts again; shoulder, elbow, wrist. The angle at the elbow
    // is 180 deg - flexion.
    panel.pickJointBox()->setCurrentIndex(1);
    for (QPointF p : {sh, elbow, wrist}) click(p);
    QCOMPARE(view->pickedPoints().size(), std::size_t{3});
    const QString el = panel.pickLabel()->text();
    const double tol_el = tolerance(sh, elbow, wrist);
    QVERIFY2(std::abs(degreesAfter(el, "Angle at the elbow") - (180.0 - elbow_deg)) < tol_el,
             qPrintable(el));
    QVERIFY2(std::abs(degreesAfter(el, "Elbow flexion") - elbow_deg) < tol_el, qPrintable(el));

    // Leaving picking mode clears the points.
    panel.pickButton()->click();
    QVERIFY(!view->picking());
    QVERIFY(view->pickedPoints().empty());
  }

  void theMarkerSheetUsesTheEditedDictionaryIdsAndSize() {
    QTemporaryDir dir;
    MeasurePanel panel;
    auto* form = panel.setupForm();
    form->dictionaryBox()->setCurrentText("DICT_5X5_100");
    QCOMPARE(form->idBox(MarkedSegment::Trunk)->maximum(), 99);  // ids 0-99 in DICT_5X5_100
    form->idBox(MarkedSegment::Forearm)->setValue(42);
    form->sizeEditor()->setValueSi(0.040);
    QCOMPARE(form->setup().dictionary, std::string("DICT_5X5_100"));
    QCOMPARE(form->setup().ids[2], 42);
    QCOMPARE(form->markerSizeM(), 0.040);
    const QString pdf = dir.filePath("sheet.pdf");
    QCOMPARE(panel.saveMarkerSheet(pdf), QString());
    QFile f(pdf);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.read(5) == "%PDF-");
    // The size editor's range is the core's: 10-180 mm.
    QCOMPARE(form->sizeEditor()->minimum(), 10.0);
    QCOMPARE(form->sizeEditor()->maximum(), 180.0);
    QCOMPARE(panel.saveMarkerSheet(dir.filePath("sheet.svg")), QString());  // Qt's, for free
    QVERIFY(!panel.saveMarkerSheet(dir.filePath("sheet.txt")).isEmpty());   // PDF, SVG or PNG
  }

  void theMainWindowHasTheMeasureTab() {
    studio::MainWindow w;
    QTabWidget* tabs = w.views();
    QVERIFY(w.selectView("measure"));  // the view's page holds the panel (in a scroll area)
    QVERIFY(tabs->currentWidget()->isAncestorOf(w.measurePanel()));
    QCOMPARE(tabs->tabText(tabs->currentIndex()), QString("Measure"));
  }
};

EXO_QTEST_MAIN(TestMeasureView)
#include "test_measure_view.moc"
