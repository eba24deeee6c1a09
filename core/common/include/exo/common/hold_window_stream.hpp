#pragma once
// Streaming form of the held-posture rule (hold_window.hpp) for a controller that sees one
// angle sample at a time, e.g. the device's PATA capture in mode -1 (seed 002, SPEC 4.3).
// Same rule, same windows, same arithmetic: windows of `window_s` seconds from the first sample
// fed, [t0 + k w, t0 + (k+1) w); a window is judged when the first sample at or beyond its end
// arrives (finish() judges the last one the way findHeldWindow does at the end of a trace); the
// first window with max - min below `max_spread_rad` is the result. Fed the same trace, this
// gives bit for bit what findHeldWindow gives (pinned by tests/control/test_hold_window_stream).

#include <optional>
#include <vector>

#include "exo/common/hold_window.hpp"

namespace exo {

class HeldWindowTracker {
 public:
  /// InputError unless window_s and max_spread_rad are finite and positive.
  explicit HeldWindowTracker(double window_s = kHoldWindowS,
                             double max_spread_rad = kHoldSpreadRad);

  /// Feeds one sample (time in s, angle in rad). Returns the held window when this sample
  /// closes the first qualifying one; afterwards the result stays (found()) and further samples
  /// are ignored. InputError for a non-finite sample or a time before the previous one.
  std::optional<HeldWindow> feed(double time_s, double angle_rad);

  /// End of the trace: judges the last window if the trace reached its end (to within
  /// 1e-12 w, as findHeldWindow does). Returns the result so far.
  std::optional<HeldWindow> finish();

  /// The held window found so far, if any.
  const std::optional<HeldWindow>& found() const { return found_; }
  /// Starts again: the next sample fed is a new trace's first.
  void reset();

 private:
  std::optional<HeldWindow> judge();
  double window_s_;
  double max_spread_rad_;
  std::size_t count_ = 0;  // samples fed so far (index of the next one)
  double t0_ = 0.0, last_t_ = 0.0;
  double start_ = 0.0, end_ = 0.0;  // current window [start, end)
  std::size_t first_ = 0;           // index of the current window's first sample
  std::vector<double> angles_;      // the current window's samples, in order (summed in order)
  std::optional<HeldWindow> found_;
};

}  // namespace exo
