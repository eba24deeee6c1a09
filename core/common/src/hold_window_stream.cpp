#include "exo/common/hold_window_stream.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "exo/common/check.hpp"

namespace exo {

HeldWindowTracker::HeldWindowTracker(double window_s, double max_spread_rad)
    : window_s_(window_s), max_spread_rad_(max_spread_rad) {
  requirePositive("Window length", "window_s", window_s, "s");
  requirePositive("Window spread limit", "max_spread_rad", max_spread_rad, "rad");
}

void HeldWindowTracker::reset() {
  count_ = 0;
  angles_.clear();
  found_.reset();
}

std::optional<HeldWindow> HeldWindowTracker::judge() {
  if (angles_.empty()) return std::nullopt;
  const auto [lo, hi] = std::minmax_element(angles_.begin(), angles_.end());
  const double spread = *hi - *lo;
  if (spread < max_spread_rad_) {
    double sum = 0.0;
    for (double a : angles_) sum += a;
    found_ = HeldWindow{first_, first_ + angles_.size(), start_,
                        sum / static_cast<double>(angles_.size()), spread};
  }
  return found_;
}

std::optional<HeldWindow> HeldWindowTracker::feed(double time_s, double angle_rad) {
  if (found_) return std::nullopt;
  if (!std::isfinite(time_s) || !std::isfinite(angle_rad))
    throw InputError("time_s", "angle sample " + std::to_string(count_) + " is not finite");
  if (count_ > 0 && time_s < last_t_)
    throw InputError("time_s",
                     "angle trace time goes backwards at sample " + std::to_string(count_));
  if (count_ == 0) t0_ = time_s;
  if (count_ > 0 && time_s >= end_) {
    if (judge()) return found_;
    angles_.clear();
  }
  if (angles_.empty()) {  // this sample opens a window (the same floor() as findHeldWindow)
    const double k = std::floor((time_s - t0_) / window_s_);
    start_ = t0_ + k * window_s_;
    end_ = start_ + window_s_;
    first_ = count_;
  }
  angles_.push_back(angle_rad);
  last_t_ = time_s;
  ++count_;
  return std::nullopt;
}

std::optional<HeldWindow> HeldWindowTracker::finish() {
  if (found_ || angles_.empty()) return found_;
  if (last_t_ < end_ - 1e-12 * window_s_) return std::nullopt;  // trailing partial window
  return judge();
}

}  // namespace exo
