// The Measure view's photo overlay as a pure function (widgets/src/measure_overlay.hpp).

#include <QTest>

#include "exo/common/units.hpp"
#include "measure_overlay.hpp"
#include "qt_test_main.hpp"

using namespace exo;
using namespace exo::widgets;

namespace {
imaging::MarkerQuad square(int id, double x, double y) {
  imaging::MarkerQuad q;
  q.id = id;
  q.corners = {imaging::Vec2{x, y}, imaging::Vec2{x + 40, y}, imaging::Vec2{x + 40, y + 40},
               imaging::Vec2{x, y + 40}};
  return q;
}
}  // namespace

class TestMeasureOverlay : public QObject {
  Q_OBJECT
 private slots:
  void drawsEveryMarkerAndTheAnglesTurnedForTheFacing() {
    imaging::FrameMeasurement fr;
    fr.markers = {square(0, 100, 100), square(1, 200, 100), square(2, 300, 100)};
    fr.shoulder_rad = degToRad(90.0);
    fr.elbow_rad = degToRad(30.0);
    const MeasureOverlay right = makeMeasureOverlay(fr, imaging::Facing::Right);
    QCOMPARE(right.markers.size(), std::size_t{3});
    QVERIFY(right.markers[1].label.contains("id 1"));
    QCOMPARE(right.angles.size(), std::size_t{2});
    // The shoulder arc sits at the upper-arm marker's centre; facing right turns it clockwise
    // on screen by -angle (D-STUDIO-MEASURE-3), facing left the other way.
    QCOMPARE(right.angles[0].vertex, QPointF(220, 120));
    QVERIFY(qAbs(right.angles[0].sweep_rad + degToRad(90.0)) < 1e-12);
    QCOMPARE(right.angles[0].text, QString("shoulder 90.0°"));
    QCOMPARE(right.angles[1].text, QString("elbow 30.0°"));
    const MeasureOverlay left = makeMeasureOverlay(fr, imaging::Facing::Left);
    QVERIFY(qAbs(left.angles[0].sweep_rad - degToRad(90.0)) < 1e-12);
  }

  void aMissingMarkerDrawsNoAngleThatNeedsIt() {
    imaging::FrameMeasurement fr;
    fr.markers = {square(0, 100, 100), std::nullopt, square(2, 300, 100)};
    fr.shoulder_rad = degToRad(90.0);  // not drawable without the upper-arm marker
    const MeasureOverlay o = makeMeasureOverlay(fr, imaging::Facing::Right);
    QCOMPARE(o.markers.size(), std::size_t{2});
    QVERIFY(o.angles.empty());
  }
};

EXO_QTEST_MAIN(TestMeasureOverlay)
#include "test_measure_overlay.moc"
