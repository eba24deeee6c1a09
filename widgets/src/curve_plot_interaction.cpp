// CurvePlot's readout under the mouse, zoom and pan (curve_plot.hpp; D-LIVE-2, D-LIVE-3).

#include <QAction>
#include <QChart>
#include <QGraphicsLineItem>
#include <QLabel>
#include <QLineSeries>
#include <QMouseEvent>
#include <QValueAxis>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>

#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/theme.hpp"

namespace exo::widgets {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kWheelStep = 0.85;  ///< range factor per wheel notch (120 eighths of a degree)
constexpr double kMinSpan = 1e-3;    ///< narrowest zoom, as a fraction of the whole x range
}  // namespace

void CurvePlot::setInteractive(bool on) {
  interactive_ = on;
  viewport()->setMouseTracking(on);
  if (on && !reset_action_) {
    reset_action_ = new QAction(tr("Reset zoom"), this);
    reset_action_->setObjectName("reset_zoom");
    reset_action_->setShortcut(Qt::Key_Home);
    reset_action_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(reset_action_, &QAction::triggered, this, &CurvePlot::resetZoom);
    addAction(reset_action_);
    setContextMenuPolicy(Qt::ActionsContextMenu);
    cursor_line_ = new QGraphicsLineItem(chart());
    cursor_line_->setPen(cursorPen());
    cursor_line_->setZValue(20);
    cursor_line_->hide();
    readout_label_ = new QLabel(viewport());
    readout_label_->setObjectName("readout");
    readout_label_->setTextFormat(Qt::RichText);
    readout_label_->setAttribute(Qt::WA_TransparentForMouseEvents);
    readout_label_->setForegroundRole(QPalette::ToolTipText);
    readout_label_->setBackgroundRole(QPalette::ToolTipBase);
    readout_label_->setAutoFillBackground(true);
    readout_label_->setFrameShape(QFrame::Box);
    readout_label_->setMargin(4);
    readout_label_->hide();
  }
  if (!on) setCursorX(kNaN);
}

void CurvePlot::setCursorX(double x) {
  const bool same = (std::isnan(x) && std::isnan(cursor_x_)) || x == cursor_x_;
  cursor_x_ = x;
  placeReadout();
  if (!same) emit cursorMoved(x);
}

double CurvePlot::valueAt(const QString& id, double x) const {
  const QLineSeries* s = curves_.value(id, nullptr);
  if (!s || s->count() < 2 || std::isnan(x)) return kNaN;
  const QList<QPointF> pts = s->points();  // implicitly shared: no copy
  if (x < pts.front().x() || x > pts.back().x()) return kNaN;
  const auto hi = std::lower_bound(pts.begin(), pts.end(), x,
                                   [](const QPointF& p, double v) { return p.x() < v; });
  if (hi == pts.begin()) return hi->y();
  const auto lo = hi - 1;
  const double span = hi->x() - lo->x();
  if (span <= 0.0) return lo->y();
  const double t = (x - lo->x()) / span;
  return lo->y() + t * (hi->y() - lo->y());
}

QString CurvePlot::readoutText() const {
  if (std::isnan(cursor_x_)) return {};
  if (readout_) return readout_(cursor_x_);
  QString text = QString("<b>%1: %2</b>").arg(axis_x_->titleText()).arg(cursor_x_, 0, 'f', 1);
  for (auto it = curves_.begin(); it != curves_.end(); ++it) {
    if (it.value()->count() < 3) continue;  // a vertical mark line has no value at x
    const double y = valueAt(it.key(), cursor_x_);
    if (!std::isnan(y)) text += QString("<br>%1: %2").arg(it.value()->name()).arg(y, 0, 'f', 2);
  }
  return text;
}

void CurvePlot::placeReadout() {
  if (!cursor_line_) return;
  const QRectF area = chart()->plotArea();
  const double x0 = axis_x_->min(), x1 = axis_x_->max();
  if (std::isnan(cursor_x_) || cursor_x_ < x0 || cursor_x_ > x1 || area.isEmpty() || x1 <= x0) {
    cursor_line_->hide();
    readout_label_->hide();
    return;
  }
  const double px = area.left() + (cursor_x_ - x0) / (x1 - x0) * area.width();
  cursor_line_->setLine(px, area.top(), px, area.bottom());
  cursor_line_->show();
  readout_label_->setText(readoutText());
  readout_label_->adjustSize();
  // Beside the line near the top, on the side with room.
  const QPoint at = mapFromScene(chart()->mapToScene(QPointF(px, area.top())));
  const int gap = 8;
  int left = at.x() + gap;
  if (left + readout_label_->width() > viewport()->width())
    left = at.x() - gap - readout_label_->width();
  readout_label_->move(std::max(0, left), at.y() + gap);
  readout_label_->show();
  readout_label_->raise();
}

QPointF CurvePlot::valueOf(const QPoint& viewport_pos) const {
  const QPointF c = chart()->mapFromScene(mapToScene(viewport_pos));
  const QRectF area = chart()->plotArea();
  if (area.isEmpty()) return {kNaN, kNaN};
  const double x =
      axis_x_->min() + (c.x() - area.left()) / area.width() * (axis_x_->max() - axis_x_->min());
  const double y =
      axis_y_->max() - (c.y() - area.top()) / area.height() * (axis_y_->max() - axis_y_->min());
  return {x, y};
}

void CurvePlot::zoomAbout(double x, double y, double factor) {
  const double whole = x_max_ - x_min_;
  double x0 = x - (x - axis_x_->min()) * factor, x1 = x + (axis_x_->max() - x) * factor;
  if (x1 - x0 >= whole) {  // out past the whole range: the whole range again
    resetZoom();
    return;
  }
  if (x1 - x0 < kMinSpan * whole) return;
  const double y0 = y - (y - axis_y_->min()) * factor, y1 = y + (axis_y_->max() - y) * factor;
  zoomed_ = true;
  axis_x_->setRange(x0, x1);
  axis_y_->setRange(y0, y1);
  placeReadout();
}

void CurvePlot::pan(double dx, double dy) {
  zoomed_ = true;
  axis_x_->setRange(axis_x_->min() + dx, axis_x_->max() + dx);
  axis_y_->setRange(axis_y_->min() + dy, axis_y_->max() + dy);
  placeReadout();
}

void CurvePlot::resetZoom() {
  zoomed_ = false;
  axis_x_->setRange(x_min_, x_max_);
  rescaleY();
  placeReadout();
}

void CurvePlot::mouseMoveEvent(QMouseEvent* event) {
  if (!interactive_) {
    QChartView::mouseMoveEvent(event);
    return;
  }
  const QPoint pos = event->position().toPoint();
  if (dragging_) {
    const QPointF from = valueOf(drag_from_), to = valueOf(pos);
    drag_from_ = pos;
    pan(from.x() - to.x(), from.y() - to.y());
  }
  const bool inside = chart()->plotArea().contains(chart()->mapFromScene(mapToScene(pos)));
  setCursorX(inside ? valueOf(pos).x() : kNaN);
}

void CurvePlot::mousePressEvent(QMouseEvent* event) {
  if (interactive_ && event->button() == Qt::LeftButton) {
    dragging_ = true;
    drag_from_ = event->position().toPoint();
    viewport()->setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (!interactive_ && event->button() == Qt::LeftButton) {  // a point picked on a still plot
    const QPoint pos = event->position().toPoint();
    if (chart()->plotArea().contains(chart()->mapFromScene(mapToScene(pos)))) {
      const QPointF v = valueOf(pos);
      emit pointClicked(v.x(), v.y());
    }
  }
  QChartView::mousePressEvent(event);
}

void CurvePlot::mouseReleaseEvent(QMouseEvent* event) {
  if (interactive_ && event->button() == Qt::LeftButton) {
    dragging_ = false;
    viewport()->unsetCursor();
    return;
  }
  QChartView::mouseReleaseEvent(event);
}

void CurvePlot::mouseDoubleClickEvent(QMouseEvent* event) {
  if (interactive_ && event->button() == Qt::LeftButton) {
    resetZoom();
    return;
  }
  QChartView::mouseDoubleClickEvent(event);
}

void CurvePlot::wheelEvent(QWheelEvent* event) {
  if (!interactive_) {  // a plot in a scrolled page: as before, the page may scroll
    QChartView::wheelEvent(event);
    return;
  }
  const QPointF at = valueOf(event->position().toPoint());
  if (std::isnan(at.x())) return;
  zoomAbout(at.x(), at.y(), std::pow(kWheelStep, event->angleDelta().y() / 120.0));
  event->accept();
}

void CurvePlot::leaveEvent(QEvent* event) {
  QChartView::leaveEvent(event);
  if (interactive_ && !dragging_) setCursorX(kNaN);
}

void CurvePlot::resizeEvent(QResizeEvent* event) {
  QChartView::resizeEvent(event);
  placeReadout();
}

QPen CurvePlot::cursorPen() const {
  return QPen(themedColour(QColor(0x55, 0x55, 0x55, 160), palette()), 1.0, Qt::DashLine);
}

}  // namespace exo::widgets
