// Non-virtual members of Mechanism. torque-b's copy so that its branch builds alone; the lead
// keeps torque-a's version of this file at merge.

#include "exo/torque/mechanism.hpp"

#include "exo/common/check.hpp"

namespace exo::torque {

ParamValues Mechanism::defaults() const {
  ParamValues p;
  for (const auto& m : params()) p.push_back(m.default_value);
  return p;
}

std::size_t Mechanism::indexOf(const std::string& key) const {
  const auto& metas = params();
  for (std::size_t i = 0; i < metas.size(); ++i)
    if (metas[i].key == key) return i;
  std::string known;
  for (const auto& m : metas) known += (known.empty() ? "" : ", ") + m.key;
  throw InputError(key, "unknown parameter '" + key + "' for mechanism " + id() +
                            ": expected one of " + known);
}

}  // namespace exo::torque
