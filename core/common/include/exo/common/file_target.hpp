#pragma once
// What a path names before anything is written to it: a regular file (or nothing yet), or
// something a write must not replace (a device node, a FIFO, a directory, a link to one of
// those), and whether two paths name the same file. writeFileAtomic and the CLI's output check
// use it (docs/decisions.md D-BAD-OUT-1).

#include <string>

namespace exo {

/// Where a write to `path` lands: `path` itself, or for a symbolic link the regular file it
/// leads to (the link is kept, its target replaced). Throws InputError(field) naming the path
/// and what it is when it exists and is not a regular file, or is a link that leads nowhere or
/// to something else.
std::string resolveWriteTarget(const std::string& path, const std::string& field);

/// True when `a` and `b` name the same file: the same inode when both exist (links followed),
/// otherwise the same absolute path once the existing part of each is resolved.
bool isSameFile(const std::string& a, const std::string& b);

}  // namespace exo
