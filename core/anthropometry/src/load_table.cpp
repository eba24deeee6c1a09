#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/units.hpp"

namespace exo {

CsvTable makeLoadTable(const std::vector<double>& theta_rad, const std::vector<double>& torque_Nm) {
  std::vector<double> deg;
  deg.reserve(theta_rad.size());
  for (double t : theta_rad) deg.push_back(cleanDeg(t));
  return {{"angle_deg", "torque_Nm"}, {deg, torque_Nm}};
}

}  // namespace exo
