// Arm load curve: one 1801-sample curve (0.1 deg steps) for a bent arm with a tool.
#include <benchmark/benchmark.h>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/units.hpp"

static void BM_LoadCurve1801(benchmark::State& state) {
  const exo::Wearer w = exo::makeWearer({1.75, 70.0});
  exo::LoadCase load;
  load.elbow_flexion_rad = exo::degToRad(30.0);
  load.tool_mass_kg = 1.0;
  const auto grid = exo::makeAngleGrid(exo::degToRad(0.1), exo::kPi);
  for (auto _ : state) benchmark::DoNotOptimize(exo::calcLoadCurve(w, load, grid));
}
BENCHMARK(BM_LoadCurve1801)->Unit(benchmark::kMicrosecond);
