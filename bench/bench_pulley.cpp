// Rope generators: one 1801-sample curve (0.1 deg steps) of the HIT-POSE pulley generator and of
// the HIT-SASE motorised generator (level 1, which includes the PATA fixed point of eq. 9), a
// level table and a beta solve. Target (issue 3): a curve under 100 us.
// Run: tools/bench.sh --benchmark_filter='Pulley|Motorised|Beta'
#include <benchmark/benchmark.h>

#include "exo/anthropometry/wearer.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley.hpp"
#include "exo/torque/pulley_beta.hpp"

static void BM_PulleyCurve1801(benchmark::State& state) {
  const exo::torque::PulleyMechanism m;
  const auto p = m.defaults();
  const auto grid = exo::torque::makeUniformGrid(1801);
  for (auto _ : state) benchmark::DoNotOptimize(m.calcCurve(p, grid));
}
BENCHMARK(BM_PulleyCurve1801)->Unit(benchmark::kMicrosecond);

static void BM_MotorisedCurve1801(benchmark::State& state) {
  const exo::torque::MotorisedMechanism m;
  const auto p = m.defaults();
  const auto grid = exo::torque::makeUniformGrid(1801);
  for (auto _ : state) benchmark::DoNotOptimize(m.calcCurve(p, grid));
}
BENCHMARK(BM_MotorisedCurve1801)->Unit(benchmark::kMicrosecond);

static void BM_MotorisedLevelTable(benchmark::State& state) {
  const exo::torque::MotorisedMechanism m;
  const auto p = m.defaults();
  const exo::Wearer w = exo::makeWearer({1.75, 77.0});
  for (auto _ : state) benchmark::DoNotOptimize(exo::torque::calcLevelTable(w, 0.1, p));
}
BENCHMARK(BM_MotorisedLevelTable)->Unit(benchmark::kMicrosecond);

static void BM_SolveBetaPulley(benchmark::State& state) {
  const exo::torque::PulleyMechanism m;
  const auto p = m.defaults();
  for (auto _ : state)
    benchmark::DoNotOptimize(exo::torque::solveBetaForPata(m, p, exo::degToRad(120.0)));
}
BENCHMARK(BM_SolveBetaPulley)->Unit(benchmark::kMillisecond);
