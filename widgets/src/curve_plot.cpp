#include "exo/widgets/curve_plot.hpp"

#include <QChart>
#include <QEvent>
#include <QFontMetricsF>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>

#include "exo/widgets/theme.hpp"

namespace exo::widgets {

// The view is built with its chart: QChartView(parent) would make a default chart that a later
// setChart() releases without deleting (LeakSanitizer found one per plot).
CurvePlot::CurvePlot(QWidget* parent) : QChartView(new QChart, parent) {
  QChart* chart = this->chart();
  chart->setTitle(tr("Shoulder torque"));
  chart->legend()->setAlignment(Qt::AlignBottom);
  // Each legend entry is drawn as its series is: a line with its pen (solid, dashed, dotted), a
  // marker with its shape, so curves and points of one colour stay apart (D-LIVE-4).
  chart->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);
  cursor_x_ = std::numeric_limits<double>::quiet_NaN();
  axis_x_ = new QValueAxis;
  x_title_ = tr("Shoulder flexion θ (deg)");
  axis_x_->setTitleText(x_title_);
  axis_x_->setRange(0.0, 180.0);
  axis_x_->setTickCount(10);
  axis_x_->setLabelFormat("%.0f");
  axis_y_ = new QValueAxis;
  nice_y_ = new QValueAxis(this);
  axis_y_->setTitleText(tr("Torque (N·m)"));
  axis_y_->setRange(0.0, 1.0);
  axis_y_->setLabelFormat("%.1f");
  chart->addAxis(axis_x_, Qt::AlignBottom);
  chart->addAxis(axis_y_, Qt::AlignLeft);
  setRenderHint(QPainter::Antialiasing);
  setMinimumSize(480, 320);
  styleChart(*chart, palette());
  connect(chart, &QChart::plotAreaChanged, this, &CurvePlot::fitTicks);
}

void CurvePlot::setAutoTicks(bool on) {
  auto_ticks_ = on;
  if (on) fitTicks(chart()->plotArea());
}

void CurvePlot::fitTicks(const QRectF& plot_area) {
  if (!auto_ticks_ || plot_area.width() <= 0.0) return;
  constexpr double kMinPxPerLabel = 40.0;  // "180" and a gap in the default font
  int ticks = 3;
  for (int n : {10, 7, 5, 4})
    if (plot_area.width() / (n - 1) >= kMinPxPerLabel) {
      ticks = n;
      break;
    }
  if (axis_x_->tickCount() != ticks) axis_x_->setTickCount(ticks);
  // The title loses words from the front rather than its unit at the end ("θ (deg)").
  const QFontMetricsF fm(axis_x_->titleFont());
  QStringList words = x_title_.split(' ');
  while (words.size() > 2 && fm.horizontalAdvance(words.join(' ')) > plot_area.width())
    words.removeFirst();
  const QString title = words.join(' ');
  if (axis_x_->titleText() != title) axis_x_->setTitleText(title);
}

void CurvePlot::changeEvent(QEvent* event) {
  if (event->type() == QEvent::PaletteChange) {
    styleChart(*chart(), palette());
    if (cursor_line_) cursor_line_->setPen(cursorPen());
  }
  QChartView::changeEvent(event);
}

void CurvePlot::setCurve(const QString& id, const QString& label, const std::vector<double>& x_deg,
                         const std::vector<double>& y_Nm, const QPen& pen) {
  QLineSeries* s = curves_.value(id, nullptr);
  if (!s) {
    s = new QLineSeries;
    s->setObjectName(id);
    chart()->addSeries(s);
    s->attachAxis(axis_x_);
    s->attachAxis(axis_y_);
    curves_.insert(id, s);
  }
  s->setName(label);
  QList<QPointF> points;
  const std::size_t n = std::min(x_deg.size(), y_Nm.size());
  points.reserve(static_cast<qsizetype>(n));
  for (std::size_t i = 0; i < n; ++i) points.append(QPointF(x_deg[i], y_Nm[i]));
  // A ghost only of a shape that really changed (a wearer edit re-sends the same assist).
  if (ghosts_.value(id).count > 0 && s->count() > 0 && s->points() != points) pushGhost(id, *s);
  s->setProperty("exo_colour", pen.color());  // the colour asked for; the theme's is drawn
  QPen themed = pen;
  themed.setColor(themedColour(pen.color(), palette()));
  s->setPen(themed);
  makeGhostRing(id);  // with the curve and styled from it, not at its first edit
  styleGhostRing(id, *s);
  s->replace(points);  // one signal, not one per point
  rescaleY();
  placeReadout();
}

void CurvePlot::setGhosts(const QString& id, int count, bool in_legend) {
  Ghosts& g = ghosts_[id];
  deleteGhostRing(g);
  g.count = std::max(0, count);
  g.in_legend = in_legend;
  if (g.count == 0) {
    ghosts_.remove(id);
    return;
  }
  if (curves_.contains(id)) makeGhostRing(id);
}

QList<QLineSeries*> CurvePlot::ghosts(const QString& id) const {
  const auto it = ghosts_.find(id);
  return it == ghosts_.end() ? QList<QLineSeries*>() : it->series.mid(0, it->filled);
}

void CurvePlot::makeGhostRing(const QString& id) {
  const auto it = ghosts_.find(id);
  if (it == ghosts_.end() || !it->series.isEmpty()) return;
  for (int i = 0; i < it->count; ++i) {
    auto* ghost = new QLineSeries;
    ghost->setObjectName(id + "_ghost");
    chart()->addSeries(ghost);
    ghost->attachAxis(axis_x_);
    ghost->attachAxis(axis_y_);
    for (QLegendMarker* m : chart()->legend()->markers(ghost)) m->setVisible(false);
    it->series.append(ghost);
  }
  // The entry is a series of its own that never holds points: the ring's series change on
  // every edit and keep their markers hidden, this one is laid out once (D-BENCH-7).
  if (it->in_legend) {
    it->legend = new QLineSeries;
    it->legend->setObjectName(id + "_ghost");
    chart()->addSeries(it->legend);
    it->legend->attachAxis(axis_x_);
    it->legend->attachAxis(axis_y_);
  }
}

void CurvePlot::deleteGhostRing(Ghosts& g) {
  if (g.legend) g.series.append(g.legend);
  for (QLineSeries* s : g.series) {
    chart()->removeSeries(s);
    delete s;
  }
  g.series.clear();
  g.legend = nullptr;
  g.filled = 0;
}

void CurvePlot::clearGhosts() {
  for (Ghosts& g : ghosts_) {
    for (QLineSeries* s : g.series) s->clear();
    g.filled = 0;
  }
}

void CurvePlot::styleGhostRing(const QString& id, const QLineSeries& curve) {
  const auto it = ghosts_.find(id);
  if (it == ghosts_.end()) return;
  // Newest darkest. Set only what differs: a pen or a name set again re-lays out the legend and
  // the chart, hidden markers too (the first edit's repaint took 100-200 ms: D-BENCH-6).
  const QPen base = curve.pen();
  for (qsizetype i = 0; i < it->series.size(); ++i) {
    QColor c = base.color();
    c.setAlphaF(static_cast<float>(0.45 * (1.0 - static_cast<double>(i) / it->count)));
    const QPen pen(c, std::max(1.0, base.widthF() * 0.6));
    if (it->series[i]->pen() != pen) it->series[i]->setPen(pen);
  }
  // One legend entry for all of them, in the newest's pen, from the start (D-BENCH-7).
  if (it->legend) {
    const QString name = tr("%1, last %2 states").arg(curve.name()).arg(it->count);
    if (it->legend->name() != name) it->legend->setName(name);
    if (!it->series.isEmpty() && it->legend->pen() != it->series[0]->pen())
      it->legend->setPen(it->series[0]->pen());
  }
}

void CurvePlot::pushGhost(const QString& id, const QLineSeries& now) {
  if (now.count() == 0) return;
  Ghosts& g = ghosts_[id];
  makeGhostRing(id);
  if (g.series.isEmpty()) return;
  g.filled = std::min(g.filled + 1, g.count);
  for (int i = g.filled - 1; i > 0; --i) g.series[i]->replace(g.series[i - 1]->points());
  g.series[0]->replace(now.points());
  styleGhostRing(id, now);
}

void CurvePlot::setMarker(const QString& id, const QString& label, double x_deg, double y_Nm,
                          const QColor& color, QScatterSeries::MarkerShape shape) {
  setPoints(id, label, {x_deg}, {y_Nm}, color, shape);
}

void CurvePlot::setPoints(const QString& id, const QString& label, const std::vector<double>& x,
                          const std::vector<double>& y, const QColor& color,
                          QScatterSeries::MarkerShape shape) {
  QScatterSeries* s = markers_.value(id, nullptr);
  if (!s) {
    s = new QScatterSeries;
    s->setObjectName(id);
    s->setMarkerSize(9.0);
    chart()->addSeries(s);
    s->attachAxis(axis_x_);
    s->attachAxis(axis_y_);
    markers_.insert(id, s);
  }
  s->setName(label);
  s->setMarkerShape(shape);
  s->setProperty("exo_colour", color);
  s->setColor(themedColour(color, palette()));
  s->setBorderColor(color.darker());
  QList<QPointF> points;
  const std::size_t n = std::min(x.size(), y.size());
  points.reserve(static_cast<qsizetype>(n));
  for (std::size_t i = 0; i < n; ++i) points.append(QPointF(x[i], y[i]));
  s->replace(points);
  rescaleY();
}

void CurvePlot::removeCurve(const QString& id) {
  bool removed = false;
  if (QLineSeries* s = curves_.take(id)) {
    chart()->removeSeries(s);
    delete s;
    removed = true;
  }
  if (QScatterSeries* m = markers_.take(id)) {
    chart()->removeSeries(m);
    delete m;
    removed = true;
  }
  if (ghosts_.contains(id)) {
    removed = removed || ghosts_[id].filled > 0;
    deleteGhostRing(ghosts_[id]);  // made again with the curve
  }
  if (removed) rescaleY();  // showAssist removes the levels a pulley does not have, every edit
}

void CurvePlot::setAxes(const QString& title, const QString& x_title, double x_min, double x_max,
                        const QString& y_title) {
  chart()->setTitle(title);
  x_title_ = x_title;
  axis_x_->setTitleText(x_title);
  fitTicks(chart()->plotArea());
  x_min_ = x_min;
  x_max_ = x_max;
  if (!zoomed_) axis_x_->setRange(x_min, x_max);
  axis_y_->setTitleText(y_title);
}

QLineSeries* CurvePlot::curve(const QString& id) const {
  return curves_.value(id, nullptr);
}
QScatterSeries* CurvePlot::marker(const QString& id) const {
  return markers_.value(id, nullptr);
}

void CurvePlot::rescaleY() {
  if (zoomed_) return;  // the user's zoom stays while curves change
  double lo = 0.0, hi = 1.0;
  auto widen = [&](const QList<QPointF>& pts) {
    for (const QPointF& p : pts) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
  };
  for (QLineSeries* s : curves_) widen(s->points());
  for (QScatterSeries* s : markers_) widen(s->points());
  // A little headroom, then round to nice tick values (1, 2, 2.5, 5 x 10^n) so the axis does
  // not jump for small changes while a value is being dragged, and 0 stays a grid line. Worked
  // out on an axis outside the chart, and set only when it differs: every change of the
  // chart's range re-lays out every series (half of an edit's time, D-BENCH-6).
  nice_y_->setTickCount(axis_y_->tickCount());
  nice_y_->setRange(lo < 0.0 ? lo * 1.1 : 0.0, hi * 1.1);
  nice_y_->applyNiceNumbers();
  if (nice_y_->tickCount() != axis_y_->tickCount()) axis_y_->setTickCount(nice_y_->tickCount());
  if (nice_y_->min() != axis_y_->min() || nice_y_->max() != axis_y_->max())
    axis_y_->setRange(nice_y_->min(), nice_y_->max());
}

}  // namespace exo::widgets
