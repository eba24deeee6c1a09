// libFuzzer target for the preset reader (torque::parsePreset): arbitrary bytes give a preset or
// an InputError with a message, never a crash, a hang or another exception. A preset
// that was read writes back (formatPreset) to a preset that reads as the same parameters.

#include <cstddef>
#include <cstdint>
#include <string>

#include "exo/common/check.hpp"
#include "exo/torque/preset.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exo;
  const std::string text(reinterpret_cast<const char*>(data), size);
  torque::Preset p;
  try {
    p = torque::parsePreset(text, "fuzz.json");
  } catch (const InputError& e) {
    fuzz::requireMessage(e.what());
    return 0;
  }
  for (const auto& w : p.warnings) fuzz::requireShowable(w);
  const torque::Preset back = torque::parsePreset(torque::formatPreset(p), "back.json");
  fuzz::require(back.mechanism == p.mechanism && back.params == p.params);
  return 0;
}
