#include "exo/rom/dh.hpp"

namespace exo::rom {

Eigen::Isometry3d dhTransform(const DhRow& row) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(row.alpha_rad, Eigen::Vector3d::UnitX()));
  t.translate(Eigen::Vector3d(row.a_m, 0.0, 0.0));
  t.rotate(Eigen::AngleAxisd(row.theta_rad, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(0.0, 0.0, row.d_m));
  return t;
}

Eigen::Isometry3d calcChainPose(std::span<const DhRow> rows) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (const DhRow& r : rows) t = t * dhTransform(r);
  return t;
}

}  // namespace exo::rom
