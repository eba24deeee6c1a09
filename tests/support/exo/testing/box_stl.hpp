#pragma once
// An axis-aligned box as an ASCII STL file, outward triangles: the mesh part tests' test piece.

#include <string>

namespace exo::testing {

/// Writes the box [x0, x1] x [y0, y1] x [z0, z1] (in the file's unit) to `path`; returns `path`.
std::string writeBoxStl(const std::string& path, double x0, double x1, double y0, double y1,
                        double z0, double z1);

}  // namespace exo::testing
