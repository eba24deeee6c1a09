#include "exo/widgets/rom_plot.hpp"

#include "exo/common/units.hpp"
#include "exo/rom/reference.hpp"

namespace exo::widgets {

void setupRomPlot(CurvePlot& plot) {
  plot.setAxes(QObject::tr("Simulated range of motion (area below the curve)"),
               QObject::tr("Horizontal flexion/extension θh (deg)"), -90.0, 90.0,
               QObject::tr("Highest sagittal flexion θs (deg)"));
}

void showRom(CurvePlot& plot, const rom::RomMap& map, const rom::SafetyCheck& safety) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < map.h_rad.size(); ++i)
    if (map.envelope_valid[i]) {
      x.push_back(radToDeg(map.h_rad[i]));
      y.push_back(radToDeg(map.envelope_s_rad[i]));
    }
  plot.setCurve("envelope", QObject::tr("Simulated"), x, y, QPen(QColor(0x2c, 0xa0, 0x2c), 2.5));
  const double sagittal_with = radToDeg(rom::measuredRomHitPose().rows.at(0).with_rad);
  plot.setCurve("measured", QObject::tr("Measured"), {-90.0, 90.0}, {sagittal_with, sagittal_with},
                QPen(Qt::darkGray, 1.5, Qt::DashLine));
  const double limit_deg = radToDeg(safety.wearer_limit_rad);
  plot.setCurve("safety", QObject::tr("Safety limit"), {-90.0, 90.0}, {limit_deg, limit_deg},
                QPen(QColor(0xd6, 0x27, 0x28), 1.0, Qt::DotLine));
}

void clearRom(CurvePlot& plot) {
  plot.removeCurve("envelope");
  plot.removeCurve("safety");
}

}  // namespace exo::widgets
