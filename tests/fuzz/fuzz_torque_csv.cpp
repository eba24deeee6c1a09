// libFuzzer target for the torque CSV of `exostudio-cli rom --torque-csv`: the measured-curve
// reader (torque::parseMeasuredCurve, core/common's one CSV reader) followed by what rom does
// with the curve (rom::findZeroTorqueZones over the default design). Arbitrary bytes give zones
// or an InputError with a showable message, never a crash; every zone lies within the curve.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "exo/common/check.hpp"
#include "exo/rom/torque_limits.hpp"
#include "exo/torque/bench_data.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exo;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const torque::MeasuredCurve m = torque::parseMeasuredCurve(text, "torque.csv");
    for (const auto& w : m.warnings) fuzz::requireShowable(w);
    const auto zones = rom::findZeroTorqueZones(rom::RomDesign{}, m.theta_rad, m.torque_Nm, 1e-6);
    const auto [lo, hi] = std::minmax_element(m.theta_rad.begin(), m.theta_rad.end());
    for (const auto& z : zones)
      fuzz::require(z.exo_from_rad >= *lo && z.exo_to_rad <= *hi &&
                    z.exo_from_rad <= z.exo_to_rad && std::isfinite(z.wearer_from_rad) &&
                    std::isfinite(z.wearer_to_rad));
  } catch (const InputError& e) {
    fuzz::requireShowable(e.what());
  }
  return 0;
}
