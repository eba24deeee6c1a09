#pragma once
// Private to core/torque: what the motorised generator's curve and its level table both need
// from one parameter set (the force arm at the PATA, the reference length, the level-1 nut
// travel). Implemented in motorised_setting.cpp; the physics is told at the top of motorised.cpp.

#include <string>

#include "exo/torque/motorised.hpp"

namespace exo::torque::detail {

/// The shared range checks plus the one rule metadata cannot state: the level is a whole number.
std::string motorisedRangeProblem(const Mechanism& m, const ParamValues& p);

/// Everything the level stroke needs, for a valid set.
struct Setting {
  PulleyGeometry geometry;
  ForceArm arm;
  double length_ref_m = 0.0;  ///< L_A'B'(theta_r)
  double inner_tangent_m = 0.0;
  double low_nut_m = 0.0;  ///< x_n of level 1
  std::string invalid_reason;
};

Setting calcSetting(const ParamValues& p);

/// Nut travel of `level` (1..3): level 1's plus 6 mm per level.
double levelNut(const Setting& s, int level);

}  // namespace exo::torque::detail
