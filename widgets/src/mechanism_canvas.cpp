#include "mechanism_canvas.hpp"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace exo::widgets {
namespace {

using torque::Ink;
using torque::Shape;
using torque::ShapeKind;

constexpr double kPad = 8.0;  // px around the drawing and its labels
/// Below this many px per mm (D-MECHVIEW-1) the detail labels (angles, radii, pulley numbers, A',
/// B') are left out: the caption and the panel give those values.
constexpr double kDetailPxPerMm = 3.2;
/// Below this the part names (Ink::Note: "pulley 2", "hinge", ...) are left out too.
constexpr double kNotePxPerMm = 1.6;
/// The labels may shrink the drawing to this fraction of the scale that fits the frame alone;
/// beyond it they may reach past the edge (text does not shrink with the drawing).
constexpr double kLeastShrink = 0.8;

struct InkStyle {
  QPen pen;
  QBrush brush = Qt::NoBrush;
};

InkStyle styleOf(Ink ink) {
  const auto pen = [](const char* colour, double width, Qt::PenStyle style = Qt::SolidLine) {
    QPen p{QColor(colour), width, style, Qt::RoundCap, Qt::RoundJoin};
    return p;
  };
  switch (ink) {
    case Ink::Shell:
      return {pen("#888888", 5.0)};
    case Ink::Link:
      return {pen("#c49a6c", 6.0)};
    case Ink::Pulley:
      return {pen("#33567a", 1.5), QBrush(QColor("#e6eef7"))};
    case Ink::Bar:
      return {pen("#444444", 1.5), QBrush(QColor("#bbbbbb"))};
    case Ink::Centre:
      return {QPen(Qt::NoPen), QBrush(QColor("#33567a"))};
    case Ink::Rope:
      return {pen("#c0392b", 2.5)};
    case Ink::Bowden:
      return {pen("#cccccc", 7.0)};
    case Ink::Spring:
      return {pen("#6c3483", 1.6)};
    case Ink::Point:
      return {QPen(Qt::NoPen), QBrush(Qt::black)};
    case Ink::Reference:
      return {pen("#1a4f9c", 1.0, Qt::DashLine)};
    case Ink::Dimension:
      return {pen("#1a4f9c", 1.0)};
    case Ink::Angle:
      return {pen("#1a4f9c", 1.2)};
    case Ink::ForceArm:
      return {pen("#117a37", 1.8)};
    case Ink::Label:
      return {pen("#1a4f9c", 1.0)};
    case Ink::Note:
      return {pen("#222222", 1.0)};
  }
  return {pen("#222222", 1.0)};
}

void arrowHead(QPainter& p, QPointF from, QPointF tip) {
  const QPointF d = tip - from;
  const double l = std::hypot(d.x(), d.y());
  if (l < 1e-9) return;
  const QPointF u = d / l, n(-u.y(), u.x());
  const double len = std::min(7.0, 0.45 * l), half = 0.4 * len;
  p.drawLine(tip, tip - len * u + half * n);
  p.drawLine(tip, tip - len * u - half * n);
}

}  // namespace

MechanismCanvas::MechanismCanvas(QWidget* parent) : QWidget(parent) {
  setObjectName("mechanism_canvas");
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void MechanismCanvas::setDrawing(const torque::MechanismDrawing& d) {
  drawing_ = d;
  update();
}

void MechanismCanvas::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), Qt::white);
  const auto& d = drawing_;
  if (!d.valid() || d.shapes.empty()) {
    p.setPen(QColor("#b00020"));
    p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
               d.invalid_reason.empty()
                   ? tr("No mechanism to draw")
                   : tr("No drawing: %1").arg(QString::fromStdString(d.invalid_reason)));
    scale_ = 0.0;
    return;
  }
  QFont font = p.font();
  font.setPointSizeF(std::max(7.0, font.pointSizeF() * 0.85));
  p.setFont(font);
  const QFontMetricsF fm(font);
  // Fit the frame and the labels (their size is in px, not m): shrink the scale until the
  // labels' boxes fit too, then centre the whole.
  const double fw = d.frame_max.x - d.frame_min.x, fh = d.frame_max.y - d.frame_min.y;
  const double avail_w = width() - 2 * kPad, avail_h = height() - 2 * kPad;
  double px = std::max(1e-9, std::min(avail_w / fw, avail_h / fh));
  const double fit = px;
  bool details = false, notes = false;
  const auto shown = [&](const Shape& sh) {
    return sh.kind == ShapeKind::Text && (!sh.detail || details) && (sh.ink != Ink::Note || notes);
  };
  QRectF content;
  for (int pass = 0; pass < 4; ++pass) {
    details = px / 1000.0 >= kDetailPxPerMm;
    notes = px / 1000.0 >= kNotePxPerMm;
    content = QRectF(0.0, 0.0, fw * px, fh * px);  // px, origin at the frame's top left
    for (const Shape& sh : d.shapes) {
      if (!shown(sh)) continue;
      const double w = fm.horizontalAdvance(QString::fromStdString(sh.text));
      const double x = (sh.points[0].x - d.frame_min.x) * px;
      const double y = (d.frame_max.y - sh.points[0].y) * px + fm.lineSpacing() * sh.line_offset;
      const double left = sh.anchor == torque::TextAnchor::Start ? x
                          : sh.anchor == torque::TextAnchor::End ? x - w
                                                                 : x - 0.5 * w;
      content |= QRectF(left, y - fm.ascent(), w, fm.height());
    }
    const double shrink = std::min(avail_w / content.width(), avail_h / content.height());
    if (shrink >= 0.999 || px <= kLeastShrink * fit) break;
    px = std::max(kLeastShrink * fit, px * shrink);
  }
  scale_ = px;
  // Centre the drawing with its labels; when the labels cannot fit, centre the drawing itself
  // (the labels reach past the edge, the mechanism never does).
  const double ox = content.width() <= avail_w + 0.5
                        ? kPad + 0.5 * (avail_w - content.width()) - content.left()
                        : kPad + 0.5 * (avail_w - fw * px);
  const double oy = content.height() <= avail_h + 0.5
                        ? kPad + 0.5 * (avail_h - content.height()) - content.top()
                        : kPad + 0.5 * (avail_h - fh * px);
  const auto at = [&](torque::Vec2 q) {
    return QPointF(ox + (q.x - d.frame_min.x) * scale_, oy + (d.frame_max.y - q.y) * scale_);
  };
  for (const Shape& s : d.shapes) {
    const InkStyle st = styleOf(s.ink);
    p.setPen(st.pen);
    p.setBrush(st.brush);
    switch (s.kind) {
      case ShapeKind::Polyline: {
        QPolygonF poly;
        for (auto q : s.points) poly << at(q);
        p.drawPolyline(poly);
        break;
      }
      case ShapeKind::Circle: {
        const double r = std::max(s.ink == Ink::Point ? 2.0 : 0.5, s.radius_m * scale_);
        p.drawEllipse(at(s.points[0]), r, r);
        break;
      }
      case ShapeKind::Dimension: {
        const QPointF a = at(s.points[0]), b = at(s.points[1]);
        p.drawLine(a, b);
        arrowHead(p, a, b);
        arrowHead(p, b, a);
        break;
      }
      case ShapeKind::Text: {
        if (!shown(s)) break;
        const QString text = QString::fromStdString(s.text);
        const QPointF q = at(s.points[0]) + QPointF(0.0, fm.lineSpacing() * s.line_offset);
        const double w = fm.horizontalAdvance(text);
        const double x = s.anchor == torque::TextAnchor::Start ? q.x()
                         : s.anchor == torque::TextAnchor::End ? q.x() - w
                                                               : q.x() - 0.5 * w;
        p.setPen(st.pen.color());
        p.drawText(QPointF(x, q.y()), text);
        break;
      }
    }
  }
}

}  // namespace exo::widgets
