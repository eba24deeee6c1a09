#pragma once
// The held-posture rule shared by the device's PATA capture (seed 002, SPEC 4.3) and the
// measurement of a task angle from video: split the angle trace into non-overlapping windows
// of `window_s` seconds from its first sample; the first window whose max - min is below
// `max_spread_rad` is the held posture, and its mean is the task angle.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "exo/common/units.hpp"

namespace exo {

/// The rule's defaults (seed 002, HIT-SASE): a 1 s window held within 10 deg. The one place of
/// both numbers and of the words that say them (docs/decisions.md D-ONE-15).
inline constexpr double kHoldWindowS = 1.0;
inline constexpr double kHoldSpreadRad = degToRad(10.0);

/// The window's length in words: "1 s".
std::string describeHoldWindow(double window_s = kHoldWindowS);

/// The rule in words: "1 s window held within 10 deg". `degree` is how the front end writes the
/// unit after the number (" deg" on the CLI, "°" in the studio).
std::string describeHoldRule(std::string_view degree = " deg", double window_s = kHoldWindowS,
                             double max_spread_rad = kHoldSpreadRad);

struct HeldWindow {
  std::size_t first = 0;    ///< index of the window's first sample
  std::size_t last = 0;     ///< index one past its last sample
  double start_s = 0.0;     ///< window start time (s)
  double mean_rad = 0.0;    ///< mean angle over the window (rad): the task angle
  double spread_rad = 0.0;  ///< max - min over the window (rad)
};

/// The first held window, or empty when none qualifies. `time_s` must be non-decreasing and as
/// long as `angle_rad` (InputError otherwise). A window is [t0 + k w, t0 + (k+1) w); a window
/// is only judged once the trace reaches its end, so a trailing partial window never counts.
std::optional<HeldWindow> findHeldWindow(const std::vector<double>& time_s,
                                         const std::vector<double>& angle_rad,
                                         double window_s = kHoldWindowS,
                                         double max_spread_rad = kHoldSpreadRad);

}  // namespace exo
