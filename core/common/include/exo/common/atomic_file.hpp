#pragma once
// Atomic file replacement: write to a temporary file in the target's directory, flush it to
// disk, then rename over the target. A crash or kill at any point leaves either the old file or
// the new one, never a half-written file.

#include <string>
#include <string_view>

namespace exo {

/// Writes `content` to `path` atomically. A path that exists and is not a regular file (a
/// device node, a FIFO, a directory) is refused with InputError and left as it is; a symbolic
/// link to a regular file is written through (the link stays). Stale temporaries of the same
/// target left by a killed writer are removed first. Throws std::runtime_error naming the path
/// and the system error on failure; the previous file, if any, is then untouched.
void writeFileAtomic(const std::string& path, std::string_view content);

/// Reads a whole file. Throws std::runtime_error naming the path when it cannot be read or is a
/// directory ("cannot read 'd': Is a directory").
std::string readFile(const std::string& path);

}  // namespace exo
