#pragma once
// A live plot of torque curves against shoulder flexion: x is theta in degrees (0-180), y is
// torque in N m. Curves are keyed by an id so that a panel can replace its own curve (the
// wearer's load, a mechanism's torque, a bench measurement) without touching the others.

#include <QChartView>
#include <QMap>
#include <QPen>
#include <QStringList>
#include <vector>

class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace exo::widgets {

class CurvePlot : public QChartView {
  Q_OBJECT
 public:
  explicit CurvePlot(QWidget* parent = nullptr);

  /// Adds or replaces the curve `id`. x in degrees, y in N m, equal lengths.
  void setCurve(const QString& id, const QString& label, const std::vector<double>& x_deg,
                const std::vector<double>& y_Nm, const QPen& pen);
  /// Adds or replaces a labelled point (a peak, a target).
  void setMarker(const QString& id, const QString& label, double x_deg, double y_Nm,
                 const QColor& color);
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
  QValueAxis* axisY() const { return axis_y_; }

 private:
  void rescaleY();

  QValueAxis* axis_x_;
  QValueAxis* axis_y_;
  QMap<QString, QLineSeries*> curves_;
  QMap<QString, QScatterSeries*> markers_;
};

}  // namespace exo::widgets
