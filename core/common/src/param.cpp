#include "exo/common/param.hpp"

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"

#include <cmath>

namespace exo {

namespace units {
DisplayUnit metre() {
  return {"m", "m", 1.0};
}
DisplayUnit millimetre() {
  return {"m", "mm", 1000.0};
}
DisplayUnit degree() {
  return {"rad", "deg", 180.0 / kPi};
}
DisplayUnit kilogram() {
  return {"kg", "kg", 1.0};
}
DisplayUnit newtonMetre() {
  return {"N m", "N m", 1.0};
}
DisplayUnit newtonPerMm() {
  return {"N/m", "N/mm", 1e-3};
}
DisplayUnit newton() {
  return {"N", "N", 1.0};
}
DisplayUnit dimensionless() {
  return {"", "", 1.0};
}
DisplayUnit percent() {
  return {"", "%", 100.0};
}
DisplayUnit centimetre() {
  return {"m", "cm", 100.0};
}
DisplayUnit inch() {
  return {"m", "in", 1.0 / 0.0254};  // the international inch, exact
}
DisplayUnit pound() {
  return {"kg", "lb", 1.0 / 0.45359237};  // the international pound, exact
}
}  // namespace units

namespace {
// A display number without the rounding of its SI round trip: 12 significant digits.
double stated(double display) {
  if (!std::isfinite(display) || display == 0.0) return display;
  const double scale = std::pow(10.0, 11 - std::floor(std::log10(std::abs(display))));
  return std::round(display * scale) / scale;
}
}  // namespace

double displayMin(const ParamMeta& meta) {
  return stated(meta.unit.toDisplay(meta.min_value));
}
double displayMax(const ParamMeta& meta) {
  return stated(meta.unit.toDisplay(meta.max_value));
}

void checkParam(const ParamMeta& meta, double value_si) {
  checkParam(meta, value_si, meta.label, meta.key);
}

void checkParam(const ParamMeta& meta, double value_si, const std::string& label,
                const std::string& field) {
  // Inside the range as stored: taken at once (the population checks millions of values). Only
  // near a bound does the stated number decide: beta = -30 deg typed, converted to SI and back,
  // is -30.000000000000004 (D-ONE-9). Rounding is monotone, so both ways agree inside.
  if (value_si >= meta.min_value && value_si <= meta.max_value) return;
  requireInRange(label, field, stated(meta.unit.toDisplay(value_si)), displayMin(meta),
                 displayMax(meta), meta.unit.symbol);
}

const ParamMeta* findParam(const std::vector<ParamMeta>& metas, const std::string& key) {
  for (const auto& m : metas)
    if (m.key == key) return &m;
  return nullptr;
}

}  // namespace exo
