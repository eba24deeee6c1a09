#include "exo/fitting/fitter_units.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"

namespace exo::fitting {

std::string toString(UnitSystem units) {
  return units == UnitSystem::Metric ? "metric" : "imperial";
}

UnitSystem parseUnitSystem(const std::string& name) {
  if (name == "metric") return UnitSystem::Metric;
  if (name == "imperial") return UnitSystem::Imperial;
  throw InputError(
      "units", "units '" + name + "': expected 'metric' (cm, kg) or 'imperial' (ft and in, lb)");
}

ParamMeta inFitterUnits(ParamMeta meta, UnitSystem units) {
  const bool length = meta.unit.si == "m";
  if (length) {
    meta.unit = units == UnitSystem::Metric ? units::centimetre() : units::inch();
  } else if (meta.unit.si == "kg") {
    meta.unit = units == UnitSystem::Metric ? units::kilogram() : units::pound();
  } else {
    return meta;
  }
  meta.decimals = 1;
  // A step of one displayed unit (1 cm, 1 in, 1 kg, 1 lb), or the metadata's finer one.
  meta.step = std::min(meta.step > 0.0 ? meta.step : 1.0, meta.unit.fromDisplay(1.0));
  return meta;
}

std::string formatStature(double metres, UnitSystem units) {
  if (units == UnitSystem::Metric) return formatFixed(100.0 * metres, 1) + " cm";
  // Round to 0.1 in first, so 5 ft 12.0 in never appears.
  const double tenths = std::round(metres / kMetresPerInch * 10.0);
  const int feet = static_cast<int>(tenths / 120.0);
  return std::to_string(feet) + " ft " + formatFixed((tenths - feet * 120.0) / 10.0, 1) + " in";
}

std::string formatMass(double kilograms, UnitSystem units) {
  return units == UnitSystem::Metric ? formatFixed(kilograms, 1) + " kg"
                                     : formatFixed(kilograms / kKilogramsPerPound, 1) + " lb";
}

}  // namespace exo::fitting
