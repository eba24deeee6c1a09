#pragma once
// What a video's angle trace gives: the range of motion (its maximum) and the held task angle
// by the same 1 s window rule as the device's PATA capture (SPEC 4.3, exo::findHeldWindow).

#include <optional>
#include <vector>

#include "exo/common/hold_window.hpp"

namespace exo::imaging {

/// Measured samples only (frames where the angle could be measured), times non-decreasing.
struct AngleTrace {
  std::vector<double> time_s;
  std::vector<double> angle_rad;
};

struct TraceMaximum {
  double angle_rad = 0.0;  ///< the maximum of the 3-sample running median (D-IMAGING-5)
  double time_s = 0.0;     ///< time of that sample (s)
};

/// The range-of-motion maximum of a trace. A single-frame outlier (one bad detection) cannot
/// set it: the trace is first filtered by a 3-sample running median (at the ends,
/// the smaller of the end sample and its neighbour). InputError
/// (field "frames") when the trace is empty.
TraceMaximum calcTraceMaximum(const AngleTrace& trace);

/// The held posture: exo::findHeldWindow over the trace (1 s windows, spread below 10 deg).
std::optional<HeldWindow> findHeldPosture(const AngleTrace& trace);

}  // namespace exo::imaging
