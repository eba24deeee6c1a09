#pragma once
// The plots' x axis is in degrees; the core's angles are radians.

#include <algorithm>
#include <vector>

#include "exo/common/units.hpp"

namespace exo::widgets {

inline std::vector<double> toDegrees(const std::vector<double>& rad) {
  std::vector<double> deg(rad.size());
  std::transform(rad.begin(), rad.end(), deg.begin(), [](double r) { return radToDeg(r); });
  return deg;
}

}  // namespace exo::widgets
