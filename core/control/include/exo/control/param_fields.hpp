#pragma once
// A parameter struct described field by field: each ParamMeta is bound to the struct member it
// describes, so metadata lists, validation and "key=value" edits come from one table.

#include <string>
#include <vector>

#include "exo/common/check.hpp"
#include "exo/common/param.hpp"

namespace exo::control {

template <class T>
struct ParamField {
  ParamMeta meta;
  double T::*member;
};

/// The metadata of every field, in table order.
template <class T>
std::vector<ParamMeta> metasOf(const std::vector<ParamField<T>>& fields) {
  std::vector<ParamMeta> out;
  for (const auto& f : fields) out.push_back(f.meta);
  return out;
}

/// The values of every field, in table order.
template <class T>
std::vector<double> valuesOf(const std::vector<ParamField<T>>& fields, const T& value) {
  std::vector<double> out;
  for (const auto& f : fields) out.push_back(value.*(f.member));
  return out;
}

/// Checks every field of `value` against its metadata (InputError naming the first bad field).
template <class T>
void checkFields(const std::vector<ParamField<T>>& fields, const T& value) {
  for (const auto& f : fields) checkParam(f.meta, value.*(f.member));
}

/// Sets the field `key` to `value_si` after checking it. Returns false when no field has `key`.
template <class T>
bool setField(const std::vector<ParamField<T>>& fields, T& target, const std::string& key,
              double value_si) {
  for (const auto& f : fields) {
    if (f.meta.key != key) continue;
    checkParam(f.meta, value_si);
    target.*(f.member) = value_si;
    return true;
  }
  return false;
}

}  // namespace exo::control
