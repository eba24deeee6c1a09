// The ROM map: each grid pose's arm direction u = (-sin s sin h, sin s cos h, cos s) is built
// from sines and cosines tabulated once per row and column, then checked by the kernel (two
// atan2 and two square roots per cell).

#include "exo/rom/rom_map.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/check.hpp"
#include "rom_kernel.hpp"

namespace exo::rom {
namespace {

int countSamples(double lo, double hi, double step) {
  return static_cast<int>(std::floor((hi - lo) / step + 1e-9)) + 1;
}

}  // namespace

int RomGrid::countH() const {
  return countSamples(h_min_rad, h_max_rad, step_rad);
}
int RomGrid::countS() const {
  return countSamples(s_min_rad, s_max_rad, step_rad);
}

const ParamMeta& romMapStepParam() {
  static const ParamMeta meta{"step_rad",
                              "Map step",
                              "",
                              units::degree(),
                              degToRad(1.0),
                              degToRad(kRomStepMinDeg),
                              degToRad(kRomStepMaxDeg),
                              degToRad(0.25),
                              2,
                              "Distance between two poses of the map, in both angles"};
  return meta;
}

RomGrid makeRomGrid(double step_rad) {
  requireInRange("Map step", "step_deg", radToDeg(step_rad), kRomStepMinDeg, kRomStepMaxDeg, "deg");
  RomGrid g;
  g.step_rad = step_rad;
  return g;
}

std::size_t RomMap::index(int ih, int is) const {
  return static_cast<std::size_t>(ih) * s_rad.size() + static_cast<std::size_t>(is);
}

RomMap calcRomMap(const RomDesign& design, const ExoJointLimits& limits, const RomGrid& grid,
                  const Progress& progress) {
  RomMap m;
  calcRomMapInto(design, limits, grid, m, progress);
  return m;
}

void calcRomMapInto(const RomDesign& design, const ExoJointLimits& limits, const RomGrid& grid,
                    RomMap& m, const Progress& progress) {
  checkRomDesign(design);
  checkExoJointLimits(limits);
  requireInRange("Map step", "step_deg", radToDeg(grid.step_rad), kRomStepMinDeg, kRomStepMaxDeg,
                 "deg");
  const int nh = grid.countH(), ns = grid.countS();
  const auto nhs = static_cast<std::size_t>(nh), nss = static_cast<std::size_t>(ns);
  m.grid = grid;
  m.h_rad.resize(nhs);
  m.s_rad.resize(nss);
  m.cells.resize(nhs * nss);
  m.exo_h_rad.resize(nhs * nss);
  m.exo_s_rad.resize(nhs * nss);
  m.slip_m.resize(nhs * nss);
  m.envelope_s_rad.resize(nhs);
  m.envelope_valid.resize(nhs);
  for (std::size_t i = 0; i < nhs; ++i)
    m.h_rad[i] = grid.h_min_rad + static_cast<double>(i) * grid.step_rad;
  for (std::size_t i = 0; i < nss; ++i)
    m.s_rad[i] = grid.s_min_rad + static_cast<double>(i) * grid.step_rad;

  const detail::RomKernel k(design, limits);
  std::size_t free_count = 0;
  double max_slip = 0.0;
  for (std::size_t ih = 0; ih < nhs; ++ih) {
    const double sh = std::sin(m.h_rad[ih]), ch = std::cos(m.h_rad[ih]);
    std::size_t first_free = nss, top = nss;
    for (std::size_t is = 0; is < nss; ++is) {
      const double ss = std::sin(m.s_rad[is]), cs = std::cos(m.s_rad[is]);
      const PoseCheck p = k.eval(-ss * sh, ss * ch, cs);
      const std::size_t c = ih * nss + is;
      m.cells[c] = p.cell;
      m.exo_h_rad[c] = p.exo.h_rad;
      m.exo_s_rad[c] = p.exo.s_rad;
      m.slip_m[c] = p.slip_m;
      if (p.cell == RomCell::Free) {
        ++free_count;
        max_slip = std::max(max_slip, std::abs(p.slip_m));  // D-ROM-10: reported, not a limit
        if (first_free == nss)
          first_free = top = is;
        else if (top + 1 == is)
          top = is;
      }
    }
    // docs/decisions.md D-ROM-8: top of the free run from the lowest free pose.
    m.envelope_valid[ih] = first_free < nss ? 1 : 0;
    m.envelope_s_rad[ih] = first_free < nss ? m.s_rad[top] : grid.s_min_rad;
    progress.step(static_cast<double>(ih + 1) / static_cast<double>(nhs));
  }
  m.free_fraction = static_cast<double>(free_count) / static_cast<double>(nhs * nss);
  m.max_abs_slip_free_m = max_slip;
}

}  // namespace exo::rom
