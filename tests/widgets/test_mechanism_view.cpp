// The mechanism view (issue 11): the drawing follows the angle and the parameters; the scrubber
// follows setAngle; it paints the rope.

#include <QImage>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>

#include "exo/common/units.hpp"
#include "exo/torque/pulley.hpp"
#include "exo/torque/spring_cam.hpp"
#include "exo/widgets/mechanism_view.hpp"
#include "qt_test_main.hpp"

using namespace exo;
using namespace exo::widgets;

namespace {
torque::Preset presetOf(const torque::Mechanism& m, const char* name) {
  torque::Preset p;
  p.name = name;
  p.mechanism = m.id();
  p.title = m.title();
  p.params = m.defaults();
  return p;
}
}  // namespace

class TestMechanismView : public QObject {
  Q_OBJECT
 private slots:
  void setAngleChangesTheCaptionTheDrawingAndTheScrubber() {
    MechanismView v;
    const torque::PulleyMechanism m;
    v.setMechanism(presetOf(m, "pulley_hit_pose"), m.defaults());
    QSignalSpy spy(&v, &MechanismView::angleChanged);
    v.setAngle(degToRad(20.0));
    QCOMPARE(v.drawing().phase, 1);
    QVERIFY(v.caption()->text().contains("20.0°"));
    QVERIFY(v.caption()->text().contains("phase I ("));
    QCOMPARE(v.scrubber()->value(), 200);  // 0.1 deg steps
    QCOMPARE(v.angleLabel()->text(), QString("θ = 20.0°"));
    const QString at20 = v.caption()->text();
    const double ext20 = v.drawing().extension_m;
    v.setAngle(degToRad(120.0));
    QCOMPARE(v.drawing().phase, 2);
    QVERIFY(qAbs(v.drawing().theta_rad - degToRad(120.0)) < 1e-15);
    QVERIFY(v.caption()->text() != at20);
    QVERIFY(v.drawing().extension_m != ext20);
    QCOMPARE(v.scrubber()->value(), 1200);
    QCOMPARE(spy.count(), 0);  // setAngle is not echoed
    // The user's scrubber moves the drawing and says so once.
    v.scrubber()->setValue(900);
    QCOMPARE(spy.count(), 1);
    QVERIFY(qAbs(spy.at(0).at(0).toDouble() - degToRad(90.0)) < 1e-12);
    QVERIFY(qAbs(v.drawing().theta_rad - degToRad(90.0)) < 1e-12);
    QVERIFY(v.caption()->text().contains("90.0°"));
  }

  void aParameterChangeRedrawsAndTheSameValuesDoNot() {
    MechanismView v;
    const torque::PulleyMechanism m;
    torque::ParamValues p = m.defaults();
    v.setMechanism(presetOf(m, "pulley_hit_pose"), p);
    const int draws = v.drawCount();
    const double ext = v.drawing().extension_m;
    const torque::Vec2 pulley3 = v.drawing().find("pulley3")->points[0];
    v.setMechanism(presetOf(m, "pulley_hit_pose"), p);
    QCOMPARE(v.drawCount(), draws);
    p[torque::pulley_param::kBeta] = degToRad(20.0);
    v.setMechanism(presetOf(m, "pulley_hit_pose"), p);
    QCOMPARE(v.drawCount(), draws + 1);
    QVERIFY(v.drawing().extension_m != ext);
    QVERIFY(v.drawing().find("pulley3")->points[0].y > pulley3.y);
    QVERIFY(v.caption()->toolTip().contains("β = 20°"));
  }

  void theSpringCamDrawsAndABadSetShowsWhy() {
    MechanismView v;
    const torque::SpringCam cam(torque::SpringCam::Variant::ExactTangent);
    v.setMechanism(presetOf(cam, "spring_cam"), cam.defaults());
    v.setAngle(degToRad(90.0));
    QVERIFY(v.drawing().valid());
    QVERIFY(v.drawing().find("cam"));
    QVERIFY(v.caption()->text().contains("compression"));
    v.clearMechanism("the rope would cross pulley 4");
    QVERIFY(!v.drawing().valid());
    QVERIFY(v.caption()->text().contains("cross pulley 4"));
  }

  void itPaintsTheRope() {
    MechanismView v;
    const torque::PulleyMechanism m;
    v.setMechanism(presetOf(m, "pulley_hit_pose"), m.defaults());
    v.resize(360, 520);
    const QImage img = v.grab().toImage();
    int rope = 0;  // pixels of the rope's red (#c0392b), antialiasing aside
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) {
        const QColor c = img.pixelColor(x, y);
        if (c.red() > 170 && c.green() < 90 && c.blue() < 80) ++rope;
      }
    QVERIFY2(rope > 50, qPrintable(QString::number(rope)));
  }
};

EXO_QTEST_MAIN(TestMechanismView)
#include "test_mechanism_view.moc"
