#pragma once
// What the choice of segment table does to one wearer's load (issue 11: the wearer panel shows
// Winter against de Leva side by side, so the engineer sees how much the choice matters): the
// same stature, mass, sex and task through each table.

#include <vector>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"

namespace exo {

struct TableLoad {
  SegmentTableId table = SegmentTableId::Winter2009;
  double load_90_Nm = 0.0;  ///< tau_load at 90 deg with the task's arm and tool
  LoadPeak peak;            ///< the peak of that load and its angle
};

/// Each table's load for `spec` (its own table ignored) and `load`, Winter first. InputError for
/// an invalid wearer or task, as makeWearer and checkLoadCase.
std::vector<TableLoad> compareSegmentTables(const WearerSpec& spec, const LoadCase& load);

}  // namespace exo
