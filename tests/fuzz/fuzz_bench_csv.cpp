// libFuzzer target for the bench CSV of `exostudio-cli fit --data` (torque::parseMeasuredCurve
// through core/common's one CSV reader): arbitrary bytes give a measured curve, with showable
// warnings, or an InputError with a showable message, never a crash. A curve that was read has
// finite points within 0-180 deg and compares against a model (what fit does first).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/bench_data.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exo;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  torque::MeasuredCurve m;
  try {
    m = torque::parseMeasuredCurve(text, "bench.csv");
  } catch (const InputError& e) {
    fuzz::requireShowable(e.what());
    return 0;
  }
  for (const auto& w : m.warnings) fuzz::requireShowable(w);
  fuzz::require(!m.theta_rad.empty() && m.theta_rad.size() == m.torque_Nm.size());
  for (std::size_t i = 0; i < m.theta_rad.size(); ++i)
    fuzz::require(m.theta_rad[i] >= 0.0 && m.theta_rad[i] <= kPi + 1e-12 &&
                  std::isfinite(m.torque_Nm[i]));
  static const auto mech = torque::makeMechanism("spring_cam");
  const auto c = torque::compareToMeasured(*mech, mech->defaults(), m);
  fuzz::require(c.points == m.theta_rad.size() && std::isfinite(c.rms_Nm));
  return 0;
}
