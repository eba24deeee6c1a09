// libFuzzer target for the project reader (config::parseProject): arbitrary bytes give a project
// or an InputError with a message, never a crash, a hang or another exception. A
// project that was read saves (formatProject) to text that reads back as the same project.

#include <cstddef>
#include <cstdint>
#include <string>

#include "exo/common/check.hpp"
#include "exo/config/project_file.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exo;
  const std::string text(reinterpret_cast<const char*>(data), size);
  config::Project p;
  try {
    p = config::parseProject(text, "fuzz.exoproj");
  } catch (const InputError& e) {
    fuzz::requireMessage(e.what());
    return 0;
  }
  fuzz::require(config::parseProject(config::formatProject(p), "back.exoproj") == p);
  return 0;
}
