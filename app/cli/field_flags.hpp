#pragma once
// Core messages name fields, never a flag (the studio shows them too); the CLI says which flag
// gives the field where it prints them (docs/decisions.md D-ONE-15). One table of field -> flag.

#include <string>

#include "exo/common/check.hpp"
#include "exo/config/key_files.hpp"

namespace exo::cli {

/// The flag(s) that give `field` on the command line, e.g. "--task-deg"; empty for a field this
/// table does not know (most messages name their flag already, through the CLI's own checks).
std::string flagOfField(const std::string& field);

/// What main() prints after "error: ": the message, and "[--flag]" when the field has a flag
/// the message does not name.
std::string describeForCli(const InputError& e);

/// config::keyPathsIn(dir); without a default directory the message names `flag`, the option
/// that gives one.
config::KeyPaths keyPathsForCli(const std::string& dir, const std::string& flag);

}  // namespace exo::cli
