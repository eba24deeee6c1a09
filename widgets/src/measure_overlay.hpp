#pragma once
// Private to widgets: what the Measure view draws over a photo (D-STUDIO-MEASURE-3): each found
// marker's outline and axis, and the shoulder and elbow angles as arcs from the proximal
// segment's axis, turned the way the wearer faces. A pure function of the measurement, so it is
// tested without a window.

#include <QColor>
#include <QString>
#include <vector>

#include "exo/imaging/frame_measurement.hpp"
#include "exo/widgets/measure_image_view.hpp"

namespace exo::widgets {

inline const QColor kMeasureShoulderColor(0x1f, 0x77, 0xb4);
inline const QColor kMeasureElbowColor(0xff, 0x7f, 0x0e);

struct MeasureOverlay {
  std::vector<MeasureImageView::Marker> markers;
  std::vector<MeasureImageView::Angle> angles;
};

/// The overlay of one frame for a wearer facing `facing` (image pixels, y down).
MeasureOverlay makeMeasureOverlay(const imaging::FrameMeasurement& frame, imaging::Facing facing);

/// An angle as the view prints it: "92.5°".
QString measureDegrees(double rad);

}  // namespace exo::widgets
