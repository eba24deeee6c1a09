// ROM checker: what a design slider recomputes on every move. Target (issue 4): a 181 x 181
// map under 50 ms on the 2-core build machine.
#include <benchmark/benchmark.h>

#include "exo/common/units.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/rom_map.hpp"

namespace {

// Alternate two designs so nothing can be cached between iterations.
exo::rom::RomDesign designFor(std::int64_t i) {
  exo::rom::RomDesign d;
  d.phi_rad = exo::degToRad(i % 2 == 0 ? 15.0 : 14.5);
  return d;
}

}  // namespace

// Map into reused storage: the slider case (no allocation after the first call).
static void BM_RomMap181Reused(benchmark::State& state) {
  exo::rom::RomMap m;
  const exo::rom::RomGrid grid;
  std::int64_t i = 0;
  for (auto _ : state) {
    exo::rom::calcRomMapInto(designFor(i++), exo::rom::ExoJointLimits{}, grid, m);
    benchmark::DoNotOptimize(m.cells.data());
  }
  state.SetItemsProcessed(state.iterations() * 181 * 181);
}
BENCHMARK(BM_RomMap181Reused)->Unit(benchmark::kMillisecond);

// Map into a fresh RomMap (six vectors allocated per call).
static void BM_RomMap181Fresh(benchmark::State& state) {
  std::int64_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        exo::rom::calcRomMap(designFor(i++), exo::rom::ExoJointLimits{}, exo::rom::RomGrid{}));
}
BENCHMARK(BM_RomMap181Fresh)->Unit(benchmark::kMillisecond);

// The range ends by walking and bisection.
static void BM_RomRanges(benchmark::State& state) {
  std::int64_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(exo::rom::calcRomRanges(designFor(i++), exo::rom::ExoJointLimits{}));
}
BENCHMARK(BM_RomRanges)->Unit(benchmark::kMicrosecond);
