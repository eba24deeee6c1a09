#pragma once
// Physical constants and unit conversions. Everything inside core/ is SI (m, kg, N, N m, rad, s);
// display units appear only at the edges (widgets, reports, CLI text), converted with these.

#include <cmath>
#include <numbers>

namespace exo {

inline constexpr double kGravity = 9.81;  ///< Standard gravity used throughout (m/s^2), SPEC 2.
inline constexpr double kPi = std::numbers::pi;

constexpr double degToRad(double deg) {
  return deg * kPi / 180.0;
}
constexpr double radToDeg(double rad) {
  return rad * 180.0 / kPi;
}
/// An angle in degrees rounded to 1e-9 deg, so that grid values print as 11, not 10.999999999.
inline double cleanDeg(double rad) {
  return std::round(radToDeg(rad) * 1e9) / 1e9;
}

}  // namespace exo
