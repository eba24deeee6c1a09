#include "exo/common/param.hpp"

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"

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

void checkParam(const ParamMeta& meta, double value_si) {
  requireInRange(meta.label, meta.key, meta.unit.toDisplay(value_si),
                 meta.unit.toDisplay(meta.min_value), meta.unit.toDisplay(meta.max_value),
                 meta.unit.symbol);
}

const ParamMeta* findParam(const std::vector<ParamMeta>& metas, const std::string& key) {
  for (const auto& m : metas)
    if (m.key == key) return &m;
  return nullptr;
}

}  // namespace exo
