#pragma once
// The units a fitter reads and types: centimetres and kilograms, or feet and inches and pounds
// (the page's choice, remembered by the studio; the report and `exostudio-cli report --units`
// use it too). Every number stored stays SI.

#include <string>

#include "exo/common/param.hpp"

namespace exo::fitting {

enum class UnitSystem { Metric, Imperial };

inline constexpr double kMetresPerInch = 0.0254;          // exact, by definition
inline constexpr double kKilogramsPerPound = 0.45359237;  // exact, by definition

std::string toString(UnitSystem units);               ///< "metric" or "imperial"
UnitSystem parseUnitSystem(const std::string& name);  ///< InputError (field "units") otherwise

/// `meta` (a length or a mass in SI) shown in `units`: cm or in for a length, kg or lb for a
/// mass, with the decimals a fitter reads (lengths 1 decimal; masses 1). Ranges stay the
/// metadata's, so every editor and check still has one source of truth.
ParamMeta inFitterUnits(ParamMeta meta, UnitSystem units);

/// "175.0 cm", or "5 ft 8.9 in" (inches to 0.1).
std::string formatStature(double metres, UnitSystem units);
/// "70.0 kg", or "154.3 lb".
std::string formatMass(double kilograms, UnitSystem units);

}  // namespace exo::fitting
