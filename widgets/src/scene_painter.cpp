#include "exo/widgets/scene_painter.hpp"

#include <QCoreApplication>
#include <QPainter>
#include <QPolygonF>
#include <algorithm>
#include <cmath>
#include <vector>

#include "exo/common/units.hpp"

namespace exo::widgets {

Eigen::Vector3d calcLightDirection(const OrbitCamera& camera) {
  return (-camera.forward() + 0.6 * camera.screenUp() + 0.4 * camera.right()).normalized();
}

double calcShade(const Eigen::Vector3d& normal, const Eigen::Vector3d& light) {
  return 0.35 + 0.65 * std::max(0.0, normal.dot(light));
}

void paintSceneSoftware(QPainter& painter, const ArmScene& scene, const OrbitCamera& camera,
                        QSize size) {
  painter.fillRect(QRect(QPoint(0, 0), size), kSceneBackground);
  const int w = size.width(), h = size.height();
  if (w <= 0 || h <= 0) return;
  const Eigen::Vector3d eye = camera.eye(), light = calcLightDirection(camera);
  struct Face {
    double depth;
    QPolygonF polygon;
    QColor colour;
  };
  std::vector<Face> faces;
  for (const SceneObject& o : scene.objects) {
    std::vector<std::optional<Eigen::Vector3d>> screen;
    screen.reserve(o.vertices.size());
    for (const Eigen::Vector3d& v : o.vertices) screen.push_back(camera.project(v, w, h));
    for (const auto& t : o.triangles) {
      const Eigen::Vector3d &a = o.vertices[t[0]], &b = o.vertices[t[1]], &c = o.vertices[t[2]];
      const Eigen::Vector3d n = (b - a).cross(c - a);
      if (n.squaredNorm() == 0.0 || n.dot(eye - a) <= 0.0) continue;  // edge-on or facing away
      const auto &pa = screen[t[0]], &pb = screen[t[1]], &pc = screen[t[2]];
      if (!pa || !pb || !pc) continue;  // behind the near plane
      const double s = calcShade(n.normalized(), light);
      const QColor colour(int(std::lround(o.colour[0] * s)), int(std::lround(o.colour[1] * s)),
                          int(std::lround(o.colour[2] * s)));
      faces.push_back({(pa->z() + pb->z() + pc->z()) / 3.0,
                       QPolygonF({QPointF(pa->x(), pa->y()), QPointF(pb->x(), pb->y()),
                                  QPointF(pc->x(), pc->y())}),
                       colour});
    }
  }
  std::sort(faces.begin(), faces.end(),
            [](const Face& x, const Face& y) { return x.depth > y.depth; });  // far first
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, false);
  for (const Face& f : faces) {
    painter.setPen(QPen(f.colour, 1.0));  // the outline closes the seams between faces
    painter.setBrush(f.colour);
    painter.drawPolygon(f.polygon);
  }
  painter.restore();
}

QString describeCollision(const ArmScene& scene) {
  if (!scene.collides) return {};
  switch (scene.check.cell) {
    case rom::RomCell::ExoHorizontalLimit:
      return QCoreApplication::translate(
                 "SceneView",
                 "the exoskeleton's horizontal joint would have to go past its stop "
                 "(%1°)")
          .arg(radToDeg(scene.check.exo.h_rad), 0, 'f', 0);
    case rom::RomCell::ExoSagittalLimit:
      return QCoreApplication::translate(
                 "SceneView",
                 "the exoskeleton's sagittal joint would have to go past its stop (%1°)")
          .arg(radToDeg(scene.check.exo.s_rad), 0, 'f', 0);
    case rom::RomCell::ArmHitsJoint:
      return QCoreApplication::translate("SceneView",
                                         "the upper arm hits the exoskeleton's horizontal joint");
    case rom::RomCell::Free:
      break;
  }
  return {};
}

void paintSceneOverlay(QPainter& painter, const ArmScene& scene, const OrbitCamera& camera,
                       QSize size) {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  QFont font = painter.font();
  font.setPointSizeF(9.0);
  painter.setFont(font);
  const QFontMetrics fm(font);
  std::vector<QRectF> taken;  // labels never overlap: a taken place moves the next one down
  for (const SceneMarker& m : scene.markers) {
    const auto p = camera.project(m.p_m, size.width(), size.height());
    if (!p) continue;
    const QColor c(m.colour[0], m.colour[1], m.colour[2]);
    const QPointF at(p->x(), p->y());
    painter.setPen(QPen(Qt::white, 1.5));
    painter.setBrush(c);
    painter.drawEllipse(at, 4.5, 4.5);
    const QString text = QString::fromStdString(m.label);
    QRectF box(at + QPointF(8, -fm.height() / 2.0 - 1),
               QSizeF(fm.horizontalAdvance(text) + 6, fm.height() + 2));
    for (bool moved = true; moved;) {
      moved = false;
      for (const QRectF& t : taken)
        if (t.intersects(box)) {
          box.moveTop(t.bottom() + 1);
          moved = true;
        }
    }
    taken.push_back(box);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, 210));
    painter.drawRoundedRect(box, 3, 3);
    painter.setPen(c.darker(130));
    painter.drawText(box, Qt::AlignCenter, text);
  }
  if (scene.collides) {
    const QString text =
        QCoreApplication::translate("SceneView", "Collides: %1").arg(describeCollision(scene));
    QFont bold = font;
    bold.setBold(true);
    bold.setPointSizeF(10.0);
    painter.setFont(bold);
    const QFontMetrics bm(bold);
    const QRectF box(8, 8, bm.horizontalAdvance(text) + 16, bm.height() + 8);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(kCollideColour[0], kCollideColour[1], kCollideColour[2]));
    painter.drawRoundedRect(box, 4, 4);
    painter.setPen(Qt::white);
    painter.drawText(box, Qt::AlignCenter, text);
  }
  painter.restore();
}

}  // namespace exo::widgets
