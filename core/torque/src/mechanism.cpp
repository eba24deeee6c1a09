// Non-virtual members of Mechanism and parameter access by key.

#include "exo/torque/mechanism.hpp"

#include <cmath>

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
  throw InputError(
      key, "unknown parameter '" + key + "' for mechanism " + id() + ": expected one of " + known);
}

std::string findRangeProblem(const Mechanism& mech, const ParamValues& p) {
  const auto& metas = mech.params();
  if (p.size() != metas.size())
    return mech.id() + " takes " + std::to_string(metas.size()) + " parameter values, got " +
           std::to_string(p.size());
  for (std::size_t i = 0; i < metas.size(); ++i) {
    try {
      checkParam(metas[i], p[i]);
    } catch (const InputError& e) {
      return e.what();
    }
  }
  return {};
}

double getParam(const Mechanism& mech, const ParamValues& p, const std::string& key) {
  const std::size_t i = mech.indexOf(key);
  if (p.size() != mech.params().size())
    throw InputError(key, mech.id() + " takes " + std::to_string(mech.params().size()) +
                              " parameter values, got " + std::to_string(p.size()));
  return p[i];
}

ParamValues setParam(const Mechanism& mech, ParamValues p, const std::string& key,
                     double value_si) {
  const std::size_t i = mech.indexOf(key);
  if (p.size() != mech.params().size())
    throw InputError(key, mech.id() + " takes " + std::to_string(mech.params().size()) +
                              " parameter values, got " + std::to_string(p.size()));
  checkParam(mech.params()[i], value_si);
  p[i] = value_si;
  return p;
}

}  // namespace exo::torque
