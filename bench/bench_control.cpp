// Controller preview: simulated seconds per wall-clock second. The 35 s "levels" script runs
// the 2.5 kHz position loop with 4 RK4 steps per period (87 500 periods).
#include <benchmark/benchmark.h>

#include "exo/control/preview.hpp"
#include "exo/control/simple_assist_model.hpp"

static void BM_PreviewLevels35s(benchmark::State& state) {
  const exo::control::SimpleAssistModel model;
  const exo::control::Script sc = exo::control::makeScript("levels");
  exo::control::PreviewInputs in;
  in.mechanism = &model;
  in.arm = sc.arm;
  in.switches = sc.switches;
  in.initial_mode = sc.initial_mode;
  in.duration_s = sc.duration_s;
  for (auto _ : state) benchmark::DoNotOptimize(exo::control::runPreview(in));
  state.counters["sim_s_per_s"] =
      benchmark::Counter(sc.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PreviewLevels35s)->Unit(benchmark::kMillisecond);

static void BM_LoopStability(benchmark::State& state) {
  const exo::control::DriveParams d;
  const exo::control::LoopParams p = exo::control::defaultLoopParams();
  for (auto _ : state) benchmark::DoNotOptimize(exo::control::calcLoopStability(d, p));
}
BENCHMARK(BM_LoopStability)->Unit(benchmark::kMicrosecond);
