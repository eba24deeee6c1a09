// libFuzzer target for the trajectory CSV of `exostudio-cli preview --trajectory`
// (control::parseTrajectoryCsv through core/common's one CSV reader): arbitrary bytes give a
// trajectory, with showable warnings, or an InputError with a showable message, never a crash.
// A trajectory that was read has strictly increasing times and finite angles everywhere.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "exo/common/check.hpp"
#include "exo/control/arm_script.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exo;
  const std::string text(reinterpret_cast<const char*>(data), size);
  control::ArmTrajectory t;
  try {
    t = control::parseTrajectoryCsv(text, "arm.csv");
  } catch (const InputError& e) {
    fuzz::requireShowable(e.what());
    return 0;
  }
  for (const auto& w : t.warnings) fuzz::requireShowable(w);
  fuzz::require(t.time_s.size() >= 2 && t.time_s.size() == t.theta_rad.size());
  for (std::size_t i = 1; i < t.time_s.size(); ++i) fuzz::require(t.time_s[i] > t.time_s[i - 1]);
  for (double s : {-1.0, 0.0, 0.5 * t.duration(), t.duration(), t.duration() + 1.0})
    fuzz::require(std::isfinite(t.at(s)));
  return 0;
}
