// The Measure view's photo overlay (measure_overlay.hpp).

#include "measure_overlay.hpp"

#include <QCoreApplication>

#include "exo/common/units.hpp"
#include "exo/imaging/joint_angles.hpp"

namespace exo::widgets {

using namespace exo::imaging;

namespace {
QPointF qp(Vec2 v) {
  return {v.x, v.y};
}

QPointF centreOf(const MarkerQuad& q) {
  QPointF c(0, 0);
  for (const Vec2& p : q.corners) c += qp(p) / 4.0;
  return c;
}

// Rotation in the image (y down) that a positive flexion is, for this facing: forward turns
// the hanging direction (0, 1) toward +x when facing right, i.e. by -angle in image terms.
// D-STUDIO-MEASURE-3.
double imageSense(Facing f) {
  return f == Facing::Right ? -1.0 : 1.0;
}

QString tr(const char* text) {
  return QCoreApplication::translate("MeasurePanel", text);
}
}  // namespace

QString measureDegrees(double rad) {
  return QString::number(radToDeg(rad), 'f', 1) + "°";
}

MeasureOverlay makeMeasureOverlay(const FrameMeasurement& fr, Facing facing) {
  MeasureOverlay o;
  for (int i = 0; i < kMarkedSegmentCount; ++i) {
    const auto& q = fr.markers[static_cast<std::size_t>(i)];
    if (!q) continue;
    MeasureImageView::Marker mk;
    mk.label =
        QString::fromStdString(toLabel(static_cast<MarkedSegment>(i))) + tr(" (id %1)").arg(q->id);
    for (std::size_t k = 0; k < 4; ++k) mk.corners[k] = qp(q->corners[k]);
    mk.axis = qp(calcMarkerAxis(*q));  // as seen in the image (no rectification)
    o.markers.push_back(mk);
  }
  const double sense = imageSense(facing);
  const auto& trunk = fr.markers[0];
  const auto& upper = fr.markers[1];
  const auto& fore = fr.markers[2];
  if (fr.shoulder_rad && trunk && upper)
    o.angles.push_back({centreOf(*upper), qp(calcMarkerAxis(*trunk)), sense * *fr.shoulder_rad,
                        tr("shoulder %1").arg(measureDegrees(*fr.shoulder_rad)),
                        kMeasureShoulderColor});
  if (fr.elbow_rad && upper && fore)
    o.angles.push_back({centreOf(*fore), qp(calcMarkerAxis(*upper)), sense * *fr.elbow_rad,
                        tr("elbow %1").arg(measureDegrees(*fr.elbow_rad)), kMeasureElbowColor});
  return o;
}

}  // namespace exo::widgets
