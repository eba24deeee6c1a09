// libFuzzer target for the project readers (project::parseProject, and project::salvageProject,
// what the studio opens a project with): arbitrary bytes give a project or an InputError with a
// message, never a crash, a hang or another exception. A project that was read, or salvaged,
// saves (formatProject) to text that parseProject reads back as the same project.

#include <cstddef>
#include <cstdint>
#include <string>

#include "exo/common/check.hpp"
#include "exo/project/project_file.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exo;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const project::Project p = project::parseProject(text, "fuzz.exoproj");
    fuzz::require(project::parseProject(project::formatProject(p), "back.exoproj") == p);
  } catch (const InputError& e) {
    fuzz::requireMessage(e.what());
  }
  try {
    const project::ProjectRead r = project::salvageProject(text, "fuzz.exoproj");
    for (const auto& problem : r.problems) fuzz::requireMessage(problem.message);
    fuzz::require(project::parseProject(project::formatProject(r.project), "back.exoproj") ==
                  r.project);
  } catch (const InputError& e) {
    fuzz::requireMessage(e.what());
  }
  return 0;
}
