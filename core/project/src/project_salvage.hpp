#pragma once
// The body of the project reader (project_file.cpp): every part of a parsed project file read
// on its own, each bad value replaced and named (ProjectRead). Private to core/config.

#include <nlohmann/json.hpp>
#include <vector>

#include "exo/project/project_file.hpp"

namespace exo::project {

/// `file` is a JSON object whose format and version were checked.
ProjectRead salvageProjectBody(const nlohmann::json& file,
                               const std::vector<torque::Preset>* installed);

}  // namespace exo::project
