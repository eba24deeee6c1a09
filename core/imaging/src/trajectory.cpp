// Range of motion and task angle of a measured angle trace.
//
// The maximum of the raw trace would be set by any single mis-detected frame, so the ROM is
// the maximum of a 3-sample running median (at the two ends: the smaller of the end sample and its
// neighbour), which a lone outlier cannot reach while a real
// peak held for two frames or more passes unchanged (D-IMAGING-5). The task angle is the
// device's own rule, exo::findHeldWindow, applied to the measured samples with their frame
// times; frames where the angle could not be measured are simply absent from the trace.

#include "exo/imaging/trajectory.hpp"

#include <algorithm>

#include "exo/common/check.hpp"

namespace exo::imaging {

TraceMaximum calcTraceMaximum(const AngleTrace& trace) {
  const auto& a = trace.angle_rad;
  if (a.empty() || a.size() != trace.time_s.size())
    throw InputError("frames", "the angle trace has " + std::to_string(a.size()) + " angles and " +
                                   std::to_string(trace.time_s.size()) +
                                   " times: no measured frame to take a maximum from");
  TraceMaximum best{a.front(), trace.time_s.front()};
  bool first = true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    double v = a[i];
    if (i > 0 && i + 1 < a.size()) {
      double w[3] = {a[i - 1], a[i], a[i + 1]};
      std::sort(w, w + 3);
      v = w[1];
    } else if (a.size() > 1) {
      v = std::min(a[i], a[i == 0 ? 1 : i - 1]);  // an end sample counts when its neighbour agrees
    }
    if (first || v > best.angle_rad) best = {v, trace.time_s[i]};
    first = false;
  }
  return best;
}

std::optional<HeldWindow> findHeldPosture(const AngleTrace& trace) {
  return findHeldWindow(trace.time_s, trace.angle_rad);
}

}  // namespace exo::imaging
