#include "exo/widgets/measure_image_view.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace exo::widgets {
namespace {

QPointF rotated(QPointF v, double a) {
  return {v.x() * std::cos(a) - v.y() * std::sin(a), v.x() * std::sin(a) + v.y() * std::cos(a)};
}

// Text on a translucent white box so it reads over any photo.
void drawTag(QPainter& p, QPointF at, const QString& text, const QColor& color) {
  const QFontMetricsF fm(p.font());
  QRectF box = fm.boundingRect(text).adjusted(-4, -2, 4, 2);
  box.moveCenter(at);
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(255, 255, 255, 215));
  p.drawRoundedRect(box, 3, 3);
  p.setPen(color);
  p.drawText(box, Qt::AlignCenter, text);
}

}  // namespace

MeasureImageView::MeasureImageView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 240);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void MeasureImageView::setImage(const QImage& image) {
  image_ = image;
  markers_.clear();
  angles_.clear();
  picked_.clear();
  update();
}

void MeasureImageView::setOverlay(std::vector<Marker> markers, std::vector<Angle> angles) {
  markers_ = std::move(markers);
  angles_ = std::move(angles);
  update();
}

void MeasureImageView::setPicking(bool on) {
  picking_ = on;
  setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
  update();
}

void MeasureImageView::clearPicked() {
  picked_.clear();
  update();
}

QRectF MeasureImageView::imageRect() const {
  if (image_.isNull()) return {};
  const double s = scale();
  const double w = s * image_.width(), h = s * image_.height();
  return {(width() - w) / 2.0, (height() - h) / 2.0, w, h};
}

double MeasureImageView::scale() const {
  if (image_.isNull()) return 0.0;
  return std::min(static_cast<double>(width()) / image_.width(),
                  static_cast<double>(height()) / image_.height());
}

QPointF MeasureImageView::toPaint(QPointF p) const {
  const double s = scale();
  return imageRect().topLeft() + QPointF((p.x() + 0.5) * s, (p.y() + 0.5) * s);
}

QPointF MeasureImageView::imageToWidget(QPointF p) const {
  return toPaint(p) - QPointF(0.5, 0.5);
}

// D-STUDIO-MEASURE-4: pixel centres, as the core's image coordinates.
QPointF MeasureImageView::widgetToImage(QPointF w) const {
  const double s = scale();
  const QPointF d = w + QPointF(0.5, 0.5) - imageRect().topLeft();
  return {d.x() / s - 0.5, d.y() / s - 0.5};
}

void MeasureImageView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  if (image_.isNull()) return;
  p.setRenderHint(QPainter::Antialiasing);
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(imageRect(), image_);
  const double s = scale();
  QFont f = p.font();
  f.setPointSizeF(std::max(8.0, f.pointSizeF()));
  f.setBold(true);
  p.setFont(f);

  const QColor marker_color(0x00, 0xa0, 0x50);
  QPointF middle(0, 0);  // labels go outward from the markers' mean centre
  for (const Marker& m : markers_)
    for (const QPointF& c : m.corners) middle += c / (4.0 * static_cast<double>(markers_.size()));
  const QFontMetricsF fm(p.font());
  double mean_side = 0.0;
  for (const Marker& m : markers_) {
    QPolygonF quad;
    QPointF centre(0, 0);
    double side = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      quad << toPaint(m.corners[i]);
      centre += m.corners[i] / 4.0;
      const QPointF e = m.corners[(i + 1) % 4] - m.corners[i];
      side += std::hypot(e.x(), e.y()) / 4.0;
    }
    p.setPen(QPen(marker_color, 2.0));
    p.setBrush(Qt::NoBrush);
    p.drawPolygon(quad);
    // The distal axis: an arrow from the centre, 1.3 marker sides long.
    const QPointF c = toPaint(centre);
    const QPointF tip = c + m.axis * (1.3 * side * s);
    p.setPen(QPen(marker_color, 2.5));
    p.drawLine(c, tip);
    const QPointF back = -m.axis * 10.0;
    p.setBrush(marker_color);
    p.drawPolygon(QPolygonF{tip, tip + rotated(back, 0.45), tip + rotated(back, -0.45)});
    p.drawEllipse(c, 3.0, 3.0);
    mean_side += side * s / static_cast<double>(markers_.size());
    // The label beside the marker, across its axis, on the side away from the other markers.
    QPointF n(-m.axis.y(), m.axis.x());
    const QPointF out = toPaint(centre) - toPaint(middle);
    if (n.x() * out.x() + n.y() * out.y() < 0.0) n = -n;
    const QSizeF box = fm.boundingRect(m.label).size() + QSizeF(8, 4);
    const double reach = 0.8 * side * s + 6.0 + std::abs(n.x()) * box.width() / 2 +
                         std::abs(n.y()) * box.height() / 2;
    drawTag(p, c + n * reach, m.label, marker_color.darker(150));
  }

  for (const Angle& a : angles_) {
    const QPointF v = toPaint(a.vertex);
    const double r = std::clamp(2.0 * mean_side, 28.0, 60.0);  // about two marker sides
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(a.color, 1.5, Qt::DashLine));
    p.drawLine(v, v + a.from_axis * (r * 1.5));  // the proximal axis carried to the vertex
    QPainterPath arc(v + a.from_axis * r);
    const int steps = std::max(2, static_cast<int>(std::abs(a.sweep_rad) / 0.05));
    for (int k = 1; k <= steps; ++k)
      arc.lineTo(v + rotated(a.from_axis, a.sweep_rad * k / steps) * r);
    p.setPen(QPen(a.color, 3.0));
    p.drawPath(arc);
    const QPointF mid = rotated(a.from_axis, a.sweep_rad / 2.0);  // the arc's bisector
    const QSizeF box = fm.boundingRect(a.text).size() + QSizeF(8, 4);
    drawTag(p,
            v + mid * (r + 6.0 + std::abs(mid.x()) * box.width() / 2 +
                       std::abs(mid.y()) * box.height() / 2),
            a.text, a.color);
  }

  if (!picked_.empty()) {
    const QColor pick(0xd6, 0x27, 0x28);
    p.setPen(QPen(pick, 2.0));
    for (std::size_t i = 1; i < picked_.size(); ++i)
      p.drawLine(toPaint(picked_[i - 1]), toPaint(picked_[i]));
    for (std::size_t i = 0; i < picked_.size(); ++i) {
      const QPointF c = toPaint(picked_[i]);
      p.setBrush(Qt::white);
      p.setPen(QPen(pick, 2.0));
      p.drawEllipse(c, 6.0, 6.0);
      drawTag(p, c + QPointF(14.0, -14.0), QString::number(i + 1), pick);
    }
  }
}

void MeasureImageView::mousePressEvent(QMouseEvent* event) {
  if (!picking_ || image_.isNull() || event->button() != Qt::LeftButton) {
    QWidget::mousePressEvent(event);
    return;
  }
  const QPointF q = widgetToImage(event->position());
  if (q.x() < -0.5 || q.y() < -0.5 || q.x() > image_.width() - 0.5 || q.y() > image_.height() - 0.5)
    return;  // outside the photo
  if (picked_.size() == 3) picked_.clear();
  picked_.push_back(q);
  update();
  emit pointPicked(q, static_cast<int>(picked_.size()));
}

}  // namespace exo::widgets
