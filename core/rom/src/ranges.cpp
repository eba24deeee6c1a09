// Range ends by walking along a great circle of arm directions from the arm forward and
// horizontal, u(a) in the sagittal plane = (0, sin a, cos a) and in the horizontal plane
// = (-sin a, cos a, 0), and bisecting the first step that collides. A gap narrower than the
// 0.25 deg walking step can be stepped over; the map (1 deg) would not show it either.

#include "exo/rom/ranges.hpp"

#include <cmath>

#include "exo/common/units.hpp"
#include "rom_kernel.hpp"

namespace exo::rom {
namespace {

constexpr double kWalkStepRad = degToRad(0.25);

template <class Dir>
RangeEnd walk(const detail::RomKernel& k, Dir dir, double from, double to) {
  const double sign = to > from ? 1.0 : -1.0;
  const int n = static_cast<int>(std::ceil(std::abs(to - from) / kWalkStepRad - 1e-9));
  double free_a = from;
  for (int i = 1; i <= n; ++i) {
    const double a = i == n ? to : from + sign * kWalkStepRad * i;
    const Eigen::Vector3d u = dir(a);
    RomCell cell = k.eval(u.x(), u.y(), u.z()).cell;
    if (cell == RomCell::Free) {
      free_a = a;
      continue;
    }
    double lo = free_a, hi = a;
    for (int it = 0; it < 60 && std::abs(hi - lo) > 1e-12; ++it) {
      const double mid = 0.5 * (lo + hi);
      const Eigen::Vector3d um = dir(mid);
      const RomCell c = k.eval(um.x(), um.y(), um.z()).cell;
      if (c == RomCell::Free) {
        lo = mid;
      } else {
        hi = mid;
        cell = c;
      }
    }
    return {lo, cell};
  }
  return {to, RomCell::Free};
}

}  // namespace

RomRanges calcRomRanges(const RomDesign& design, const ExoJointLimits& limits) {
  // docs/decisions.md D-ROM-7: sagittal plane and horizontal plane, from the arm forward.
  checkRomDesign(design);
  checkExoJointLimits(limits);
  const detail::RomKernel k(design, limits);
  RomRanges r;
  if (k.eval(0.0, 1.0, 0.0).cell != RomCell::Free) return r;
  r.valid = true;
  const auto sagittal = [](double a) { return Eigen::Vector3d(0.0, std::sin(a), std::cos(a)); };
  const auto horizontal = [](double a) { return Eigen::Vector3d(-std::sin(a), std::cos(a), 0.0); };
  r.sagittal_max = walk(k, sagittal, kPi / 2, 1.5 * kPi);
  r.sagittal_min = walk(k, sagittal, kPi / 2, -kPi / 2);
  r.horizontal_max = walk(k, horizontal, 0.0, kPi);
  r.horizontal_min = walk(k, horizontal, 0.0, -kPi);
  return r;
}

}  // namespace exo::rom
