#pragma once
// Internal: the per-pose work of the ROM checker with every design constant precomputed, so a
// map cell costs two atan2, two square roots and a few products, and no allocation.

#include <algorithm>
#include <cmath>

#include "exo/common/units.hpp"
#include "exo/rom/coupling.hpp"

namespace exo::rom::detail {

// How far angle x (rad), taken modulo 2 pi, lies outside [lo, hi] (0 = inside).
inline double stopExcess(double x, double lo, double hi) {
  while (x < lo) x += 2 * kPi;
  while (x >= lo + 2 * kPi) x -= 2 * kPi;
  return x <= hi ? 0.0 : std::min(x - hi, lo + 2 * kPi - x);
}

class RomKernel {
 public:
  RomKernel(const RomDesign& d, const ExoJointLimits& l) : limits_(l) {
    cse_y_ = -d.db_m;
    radial_ = d.dexo_m * d.dexo_m - d.db_m * d.db_m;
    duser_ = d.duser_m;
    phi_ = d.phi_rad;
    c_ = std::cos(d.phi_rad);
    s_ = std::sin(d.phi_rad);
    const Eigen::Vector3d j = calcHorizontalJointCentre(d);
    const double reach = j.norm();
    j_ = j / reach;
    const double r = d.arm_clearance_m / reach;
    cos_clear_ = std::sqrt(1.0 - r * r);
  }

  // Wearer arm direction u (unit vector in frame 0).
  PoseCheck eval(double ux, double uy, double uz) const {
    PoseCheck out;
    // Point of the arm axis at D_exo from the CSE: |t u - c|^2 = D_exo^2, c = (0, cse_y, 0).
    const double uc = uy * cse_y_;
    const double t = uc + std::sqrt(uc * uc + radial_);
    out.sleeve_distance_m = t;
    out.slip_m = t - duser_;
    const double vx = t * ux, vy = t * uy - cse_y_, vz = t * uz;
    // Exoskeleton IK: undo RotX(-phi), read the spherical pair.
    const double wx = vx, wy = c_ * vy - s_ * vz, wz = s_ * vy + c_ * vz;
    const double rho = std::sqrt(wx * wx + wy * wy);
    double h = rho > 1e-15 * std::abs(wz) ? std::atan2(-wx, wy) : 0.0;
    double psi = std::atan2(rho, wz);
    if (h > kPi / 2) {
      h -= kPi;
      psi = -psi;
    } else if (h < -kPi / 2) {
      h += kPi;
      psi = -psi;
    }
    const double s = psi + phi_;
    // docs/decisions.md D-ROM-4: collide when no IK branch fits the stops.
    // The same sleeve direction is reached on two branches: (h, s) and (h -/+ pi, 2 phi - s).
    const double h2 = h > 0 ? h - kPi : h + kPi;
    const double s2 = 2 * phi_ - s;
    const double eh = stopExcess(h, limits_.h_min_rad, limits_.h_max_rad);
    const double es = stopExcess(s, limits_.s_min_rad, limits_.s_max_rad);
    out.exo = {h, s};
    if (eh > 0 || es > 0) {
      const double eh2 = stopExcess(h2, limits_.h_min_rad, limits_.h_max_rad);
      const double es2 = stopExcess(s2, limits_.s_min_rad, limits_.s_max_rad);
      if (eh2 == 0 && es2 == 0) {
        out.exo = {h2, s2};
      } else {
        // Blocked: report the stop of the branch that misses by less (the one the exoskeleton
        // runs into first), and that branch's pose.
        const bool second = eh2 + es2 < eh + es;
        if (second) out.exo = {h2, s2};
        const bool horizontal = second ? eh2 >= es2 : eh >= es;
        out.cell = horizontal ? RomCell::ExoHorizontalLimit : RomCell::ExoSagittalLimit;
        return out;
      }
    }
    // docs/decisions.md D-ROM-5: the arm axis within the clearance cone of the joint.
    if (ux * j_.x() + uy * j_.y() + uz * j_.z() > cos_clear_) out.cell = RomCell::ArmHitsJoint;
    return out;
  }

 private:
  ExoJointLimits limits_;
  double cse_y_ = 0, radial_ = 0, duser_ = 0, phi_ = 0, c_ = 1, s_ = 0, cos_clear_ = 1;
  Eigen::Vector3d j_ = Eigen::Vector3d::Zero();
};

}  // namespace exo::rom::detail
