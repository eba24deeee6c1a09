#include "exo/common/hold_window.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"

namespace exo {

std::string describeHoldWindow(double window_s) {
  return formatNumber(window_s) + " s";
}

std::string describeHoldRule(std::string_view degree, double window_s, double max_spread_rad) {
  return describeHoldWindow(window_s) + " window held within " +
         formatNumber(radToDeg(max_spread_rad)) + std::string(degree);
}

std::optional<HeldWindow> findHeldWindow(const std::vector<double>& time_s,
                                         const std::vector<double>& angle_rad, double window_s,
                                         double max_spread_rad) {
  if (time_s.size() != angle_rad.size())
    throw InputError("time_s", "angle trace has " + std::to_string(time_s.size()) + " times for " +
                                   std::to_string(angle_rad.size()) + " angles");
  requirePositive("Window length", "window_s", window_s, "s");
  requirePositive("Window spread limit", "max_spread_rad", max_spread_rad, "rad");
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    if (!std::isfinite(time_s[i]) || !std::isfinite(angle_rad[i]))
      throw InputError("time_s", "angle trace sample " + std::to_string(i) + " is not finite");
    if (i > 0 && time_s[i] < time_s[i - 1])
      throw InputError("time_s", "angle trace time goes backwards at sample " + std::to_string(i));
  }
  if (time_s.empty()) return std::nullopt;
  const double t0 = time_s.front();
  std::size_t first = 0;
  while (first < time_s.size()) {
    const auto k = std::floor((time_s[first] - t0) / window_s);
    const double start = t0 + k * window_s, end = start + window_s;
    std::size_t last = first;
    while (last < time_s.size() && time_s[last] < end) ++last;
    if (last == time_s.size() && time_s.back() < end - 1e-12 * window_s) break;  // partial window
    const auto [lo, hi] =
        std::minmax_element(angle_rad.begin() + static_cast<std::ptrdiff_t>(first),
                            angle_rad.begin() + static_cast<std::ptrdiff_t>(last));
    const double spread = *hi - *lo;
    if (spread < max_spread_rad) {
      double sum = 0.0;
      for (std::size_t i = first; i < last; ++i) sum += angle_rad[i];
      return HeldWindow{first, last, start, sum / static_cast<double>(last - first), spread};
    }
    first = last;
  }
  return std::nullopt;
}

}  // namespace exo
