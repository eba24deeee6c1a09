#include "exo/testing/box_stl.hpp"

#include <fstream>

namespace exo::testing {

std::string writeBoxStl(const std::string& path, double x0, double x1, double y0, double y1,
                        double z0, double z1) {
  const double v[8][3] = {{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0},
                          {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}};
  const int tri[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                          {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
  std::ofstream out(path);
  out << "solid box\n";
  for (const auto& t : tri) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (int k : t) out << "   vertex " << v[k][0] << ' ' << v[k][1] << ' ' << v[k][2] << '\n';
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid box\n";
  return path;
}

}  // namespace exo::testing
