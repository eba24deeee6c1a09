#pragma once
// A photo shown scaled to fit (aspect kept, centred) with what the measurement found drawn over
// it by Qt: each marker's outline, centre and distal axis, and each joint angle as an arc from
// the proximal segment's axis to the distal one. In picking mode a click inside the photo picks
// a point (up to three, numbered and joined; a fourth click starts again).
//
// Coordinates: image pixels as the core uses them (OpenCV: pixel centres at integer
// coordinates, x right, y down). Widget pixel (X, Y) covers [X, X+1) x [Y, Y+1); its centre
// maps to image point ((X + 0.5 - left) / s - 0.5, ...), s = displayed px per image px.

#include <QImage>
#include <QPointF>
#include <QWidget>
#include <array>
#include <vector>

namespace exo::widgets {

class MeasureImageView : public QWidget {
  Q_OBJECT
 public:
  struct Marker {
    QString label;                   ///< e.g. "upper arm (id 1)"
    std::array<QPointF, 4> corners;  ///< image px, ArUco order
    QPointF axis;                    ///< unit distal axis in the image
  };
  struct Angle {
    QPointF vertex;     ///< image px: where the arc is drawn
    QPointF from_axis;  ///< unit axis of the proximal segment (the arc starts here)
    double sweep_rad;   ///< signed rotation in the image (y down: positive = clockwise on screen)
    QString text;       ///< e.g. "shoulder 90.0°"
    QColor color;
  };

  explicit MeasureImageView(QWidget* parent = nullptr);

  /// Shows `image` (a null image shows nothing); clears overlays and picked points.
  void setImage(const QImage& image);
  const QImage& image() const { return image_; }
  void setOverlay(std::vector<Marker> markers, std::vector<Angle> angles);
  const std::vector<Marker>& markers() const { return markers_; }
  const std::vector<Angle>& angles() const { return angles_; }

  void setPicking(bool on);
  bool picking() const { return picking_; }
  /// Picked points (image px), at most three.
  const std::vector<QPointF>& pickedPoints() const { return picked_; }
  void clearPicked();

  /// Displayed pixels per image pixel (0 without an image).
  double scale() const;
  /// The widget pixel whose centre shows image point `p` (image px), before rounding.
  QPointF imageToWidget(QPointF p) const;
  /// The image point (px) at the centre of widget pixel `w`.
  QPointF widgetToImage(QPointF w) const;

  QSize sizeHint() const override { return {640, 480}; }

 signals:
  /// A point was picked (image px); `count` = points picked so far, 1 to 3.
  void pointPicked(QPointF image_px, int count);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  QRectF imageRect() const;                 // where the image is drawn (widget coordinates)
  QPointF toPaint(QPointF image_px) const;  // image px -> painter coordinates

  QImage image_;
  std::vector<Marker> markers_;
  std::vector<Angle> angles_;
  std::vector<QPointF> picked_;
  bool picking_ = false;
};

}  // namespace exo::widgets
