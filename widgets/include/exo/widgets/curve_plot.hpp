#pragma once
// A live plot of torque curves against shoulder flexion: x is theta in degrees (0-180), y is
// torque in N m. Curves are keyed by an id so that a panel can replace its own curve (the
// wearer's load, a mechanism's torque, a bench measurement) without touching the others.
//
// An interactive plot (setInteractive(), the torque view's) also has a readout under the mouse
// (a vertical line and each curve's value there; cursorMoved() tells the mechanism view), zoom
// with the wheel about the mouse, pan by dragging, and a reset (double-click, Home, the context
// menu). A curve may keep ghosts: its last few shapes drawn fading behind it while an editor is
// dragged (setGhosts()). docs/decisions.md D-LIVE-1 to D-LIVE-4.

#include <QChartView>
#include <QMap>
#include <QPen>
#include <QScatterSeries>
#include <QStringList>
#include <functional>
#include <vector>

class QAction;
class QGraphicsLineItem;
class QLabel;
class QLineSeries;
class QValueAxis;

namespace exo::widgets {

class CurvePlot : public QChartView {
  Q_OBJECT
 public:
  explicit CurvePlot(QWidget* parent = nullptr);

  /// Adds or replaces the curve `id`. x in degrees, y in N m, equal lengths.
  void setCurve(const QString& id, const QString& label, const std::vector<double>& x_deg,
                const std::vector<double>& y_Nm, const QPen& pen);
  /// Adds or replaces a labelled point (a peak, a target), drawn as `shape` (the legend shows
  /// the shape, so two markers of one colour stay apart).
  void setMarker(const QString& id, const QString& label, double x_deg, double y_Nm,
                 const QColor& color,
                 QScatterSeries::MarkerShape shape = QScatterSeries::MarkerShapeCircle);
  /// Adds or replaces a set of unconnected points (bench measurements), drawn as `shape`.
  void setPoints(const QString& id, const QString& label, const std::vector<double>& x,
                 const std::vector<double>& y, const QColor& color,
                 QScatterSeries::MarkerShape shape = QScatterSeries::MarkerShapeCircle);
  void removeCurve(const QString& id);
  /// Retitles the plot and its axes and sets the x range (the torque plot's defaults are
  /// "Shoulder flexion θ (deg)", 0-180, "Torque (N·m)"). The y range follows the curves.
  void setAxes(const QString& title, const QString& x_title, double x_min, double x_max,
               const QString& y_title);

  /// The series behind a curve or marker, or nullptr (for tests and exports).
  QLineSeries* curve(const QString& id) const;
  /// The ids of the curves shown (not the markers).
  QStringList curveIds() const { return curves_.keys(); }
  QScatterSeries* marker(const QString& id) const;
  QValueAxis* axisX() const { return axis_x_; }
  /// By default the x axis keeps at most one label per 40 px of plot (10, 7, 5, 4 or 3 ticks:
  /// 20, 30, 45, 60 or 90 deg over 0-180), so a narrow plot's labels are never elided; off for
  /// a plot that sets its own ticks.
  void setAutoTicks(bool on);
  QValueAxis* axisY() const { return axis_y_; }

  /// Curve `id` keeps its last `count` shapes as ghosts (0: none, and the ghosts go). A ghost is
  /// added when setCurve() replaces the curve's points with different ones. `in_legend`: one
  /// legend entry ("Assist, last 4 states", the newest ghost's pen), shown with the curve from
  /// the start, so that the first ghost changes no layout (D-BENCH-7).
  void setGhosts(const QString& id, int count, bool in_legend = true);
  /// Removes the ghosts of every curve (a new preset: the old shapes mean nothing).
  void clearGhosts();
  /// Curve `id`'s ghosts that hold a shape, newest first (for tests and exports).
  QList<QLineSeries*> ghosts(const QString& id) const;

  /// Readout, zoom and pan (off by default: a plot in a scrolled page leaves the wheel alone).
  void setInteractive(bool on);
  bool isInteractive() const { return interactive_; }
  /// What the readout says at x (axis units); the default lists each curve's value there.
  void setReadout(std::function<QString(double x)> readout) { readout_ = std::move(readout); }
  /// Shows the readout at x as if the mouse were there (also from the mouse); NaN hides it.
  void setCursorX(double x);
  /// The readout's x (NaN when hidden) and its text.
  double cursorX() const { return cursor_x_; }
  QString readoutText() const;
  /// The value of curve `id` at x by linear interpolation, NaN outside its points.
  double valueAt(const QString& id, double x) const;
  /// Back to the whole x range and a y range that follows the curves.
  void resetZoom();
  bool isZoomed() const { return zoomed_; }
  /// Zooms about the point (x, y) in axis units by `factor` (< 1 zooms in).
  void zoomAbout(double x, double y, double factor);
  /// Shifts both ranges by (dx, dy) in axis units.
  void pan(double dx, double dy);

 signals:
  /// The readout moved to x (axis units; NaN: the mouse left the plot).
  void cursorMoved(double x);
  /// A left click on the plot area of a plot that is not interactive, in axis units (the ROM
  /// view's map picks the 3D view's pose with it).
  void pointClicked(double x, double y);

 protected:
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;  ///< a new palette: the chart's colours follow

 private:
  QPen cursorPen() const;  ///< the readout's vertical line, in the theme's ink

 protected:
 private:
  /// A ring of `count` series made with the curve and kept: a new shape moves the points along
  /// it, so an edit adds and removes no series (each was a re-layout of the chart: D-BENCH-6).
  struct Ghosts {
    int count = 0;
    bool in_legend = true;
    QList<QLineSeries*> series;  ///< newest first; the first `filled` hold a shape
    int filled = 0;
    QLineSeries* legend = nullptr;  ///< empty, its legend entry only (when in_legend)
  };
  void rescaleY();
  void makeGhostRing(const QString& id);
  void deleteGhostRing(Ghosts& g);
  void styleGhostRing(const QString& id, const QLineSeries& curve);
  void pushGhost(const QString& id, const QLineSeries& now);
  QPointF valueOf(const QPoint& viewport_pos) const;
  void placeReadout();

  QValueAxis* axis_x_;
  QValueAxis* axis_y_;
  QValueAxis* nice_y_;  ///< outside the chart: works out rescaleY's nice range (D-BENCH-6)
  QMap<QString, QLineSeries*> curves_;
  QMap<QString, QScatterSeries*> markers_;
  QMap<QString, Ghosts> ghosts_;
  double x_min_ = 0.0, x_max_ = 180.0;  ///< the whole x range (setAxes)
  bool interactive_ = false;
  bool zoomed_ = false;
  double cursor_x_;
  std::function<QString(double)> readout_;
  QGraphicsLineItem* cursor_line_ = nullptr;
  bool auto_ticks_ = true;
  QString x_title_;  ///< the x axis title in full (a narrow plot shows its last words)
  void fitTicks(const QRectF& plot_area);
  QLabel* readout_label_ = nullptr;
  QAction* reset_action_ = nullptr;
  QPoint drag_from_;
  bool dragging_ = false;
};

}  // namespace exo::widgets
