// Issue 11: the mechanism view beside the torque plot follows the document: a parameter edit
// in the panel redraws it, undo brings the drawing back, a preset change draws the new device.

#include <QComboBox>
#include <QLabel>
#include <QSplitter>
#include <QUndoStack>

#include "exo/common/units.hpp"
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
};

EXO_QTEST_MAIN(TestMechanismInWindow)
#include "test_mechanism_in_window.moc"
