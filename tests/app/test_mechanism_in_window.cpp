// Issue 11: the mechanism view beside the torque plot follows the document: a parameter edit
// in the panel redraws it, undo brings the drawing back, a preset change draws the new device.

#include <QComboBox>
#include <QLabel>
#include <QLineSeries>
#include <QSlider>
#include <QSplitter>
#include <QUndoStack>
#include <cmath>

#include "exo/common/units.hpp"
#include "exo/torque/pulley.hpp"
#include "exo/torque/pulley_geometry.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/mechanism_panel.hpp"
#include "exo/widgets/mechanism_view.hpp"
#include "exo/widgets/param_editor.hpp"
#include "exo/widgets/param_form.hpp"
#include "main_window.hpp"
#include "qt_test_main.hpp"
#include "studio_document.hpp"

using namespace exo;

class TestMechanismInWindow : public QObject {
  Q_OBJECT
 private slots:
  void theViewSitsBesideThePlotAndFollowsEdits() {
    studio::MainWindow w;
    w.selectView("torque");
    widgets::MechanismView* view = w.mechanismView();
    QVERIFY(view);
    auto* split = qobject_cast<QSplitter*>(view->parentWidget());
    QVERIFY(split);
    QCOMPARE(split->indexOf(w.plot()), 0);
    QCOMPARE(split->indexOf(view), 1);
    QVERIFY2(view->drawing().valid(), view->drawing().invalid_reason.c_str());
    // It starts at the task's angle.
    QVERIFY(qAbs(view->angle() - w.document()->loadCase().task_angle_rad) < 1e-12);
    const std::string id = w.mechanismPanel()->mechanism().id();
    QCOMPARE(view->drawing().mechanism, id);
    auto* beta = w.mechanismPanel()->form()->editor("beta");
    QVERIFY(beta);
    const double ext = view->drawing().extension_m;
    beta->setValueSi(degToRad(20.0));
    QVERIFY(view->drawing().valid());
    QVERIFY(view->caption()->toolTip().contains("β = 20°"));
    QVERIFY(view->drawing().extension_m != ext);
    w.document()->undoStack()->undo();
    QCOMPARE(view->drawing().extension_m, ext);
    // Another device: the spring-cam draws its cam.
    auto* box = w.mechanismPanel()->findChild<QComboBox*>("preset");
    const int cam = box->findData(QString("spring_cam"));
    QVERIFY(cam >= 0);
    box->setCurrentIndex(cam);
    QCOMPARE(view->drawing().mechanism, std::string("spring_cam"));
    QVERIFY(view->drawing().find("cam"));
  }

  // Issue 21: every stated bound of every parameter of every preset, typed into its field as
  // the metadata states it, is taken by the project (beta = +-30 deg and alpha = 60 deg were
  // refused by the core's check after the field took them, D-ONE-9).
  void everyStatedBoundIsTakenByTheProject() {
    studio::MainWindow w;
    w.selectView("torque");
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* box = w.mechanismPanel()->findChild<QComboBox*>("preset");
    int bounds = 0;
    for (int i = 0; i < box->count(); ++i) {
      box->setCurrentIndex(i);
      const QString preset = box->itemData(i).toString();
      for (const ParamMeta& m : w.mechanismPanel()->mechanism().params()) {
        widgets::ParamEditor* e = w.mechanismPanel()->form()->editor(m.key);
        if (!e || !e->isEnabled() || e->isReadOnly()) continue;  // the wearer sets tau_low
        const int before = w.document()->undoStack()->index();
        for (const double shown : {displayMin(m), displayMax(m)}) {
          const QString text = QString::number(shown, 'f', m.decimals);
          e->setFocus();
          e->selectAll();
          QTest::keyClicks(e, text);
          QTest::keyClick(e, Qt::Key_Return);
          QVERIFY2(e->message().isEmpty(), qPrintable(preset + " " + text + ": " + e->message()));
          const auto& stored = w.document()->project().mechanism->params;
          QVERIFY2(
              stored.count(m.key) && std::abs(m.unit.toDisplay(stored.at(m.key)) - shown) < 1e-9,
              qPrintable(preset + " " + QString::fromStdString(m.key) + " " + text));
          const QString why = QString::fromStdString(w.document()->mechanismResult().error);
          QVERIFY2(!why.contains("not accepted"), qPrintable(preset + " " + text + ": " + why));
          ++bounds;
        }
        w.document()->undoStack()->setIndex(before);  // the preset's own values again
      }
    }
    QVERIFY(bounds >= 40);
  }

  void theDrawingFollowsTheCursorAngleAndTheScrubberMovesTheReadout() {
    studio::MainWindow w;
    w.selectView("torque");
    w.resize(1366, 768);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    widgets::MechanismView* view = w.mechanismView();
    widgets::CurvePlot* plot = w.plot();
    // The real mouse over the plot at 60 deg: the drawing is at the readout's angle.
    const QPointF at = plot->chart()->mapToPosition(QPointF(60.0, 2.0), plot->curve("load"));
    QTest::mouseMove(plot->viewport(), plot->mapFromScene(plot->chart()->mapToScene(at)));
    QVERIFY(std::abs(plot->cursorX() - 60.0) <= 180.0 / plot->chart()->plotArea().width());
    QCOMPARE(view->angle(), degToRad(plot->cursorX()));
    const torque::RopeState st = torque::calcRopeState(
        torque::pulleyGeometryOf(w.document()->mechanismValues()), view->angle());
    QVERIFY(std::abs(view->drawing().force_arm_m - st.moment_arm_m) < 1e-12);
    // The readout set by hand (keyboard, tests) moves it too; leaving the plot keeps the angle.
    plot->setCursorX(135.0);
    QCOMPARE(view->angle(), degToRad(135.0));
    QVERIFY2(view->caption()->text().contains("135"), qPrintable(view->caption()->text()));
    plot->setCursorX(std::nan(""));
    QCOMPARE(view->angle(), degToRad(135.0));
    // The scrubber puts the plot's readout at its angle.
    view->scrubber()->setValue(900);  // 0.1 deg steps
    QVERIFY(std::abs(plot->cursorX() - 90.0) < 1e-9);
    QVERIFY2(plot->readoutText().contains("θ = 90.0°"), qPrintable(plot->readoutText()));
  }
};

EXO_QTEST_MAIN(TestMechanismInWindow)
#include "test_mechanism_in_window.moc"
