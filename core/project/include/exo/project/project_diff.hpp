#pragma once
// Two projects compared by meaning (issue 11, the studio's Compare view): the wearer, the task,
// the torque generator, the shoulder structure, the controller settings and the target, field
// by field with each field's label and display unit from its metadata, in the same FieldChange
// as the device-file diff (diff.hpp). A change can be taken from one side into the other: the
// result is read back through the project reader, so it is always a valid project
// (docs/decisions.md D-COMPARE-1, D-COMPARE-2).

#include <string>
#include <vector>

#include "exo/config/diff.hpp"
#include "exo/project/project_file.hpp"

namespace exo::project {

/// One difference from `a` to `b`; `label` names it for people ("Stature (H)",
/// "Torque generator"), `text` is "1.75 → 1.80 m (+0.05)".
struct ProjectChange {
  config::FieldChange
      change;  ///< path as in the project file: "wearer.height_m", "mechanism.params.beta"
  std::string label;
};

/// The differences from `a` to `b`, in file order. When the two torque generators are different
/// mechanisms their parameters do not compare: the generator is one change ("mechanism").
std::vector<ProjectChange> diffProjects(const Project& a, const Project& b);

/// `into` with the value at `path` (a ProjectChange's path) taken from `from`: the field set,
/// or removed where `from` has none. InputError when the result is not a valid project (the
/// reader's reason) or `path` is not one of diffProjects' paths.
Project takeFromOther(const Project& into, const Project& from, const std::string& path);

}  // namespace exo::project
