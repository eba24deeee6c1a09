#include "exo/anthropometry/table_comparison.hpp"

#include "exo/common/units.hpp"

namespace exo {

std::vector<TableLoad> compareSegmentTables(const WearerSpec& spec, const LoadCase& load) {
  std::vector<TableLoad> out;
  for (const SegmentTableId id : {SegmentTableId::Winter2009, SegmentTableId::DeLeva1996}) {
    WearerSpec s = spec;
    s.table = id;
    const Wearer w = makeWearer(s);
    checkLoadCase(w, load);
    const LoadMoments m = calcLoadMoments(w, load);
    out.push_back({id, calcLoadTorque(m, degToRad(90.0)), calcLoadPeak(m)});
  }
  return out;
}

}  // namespace exo
