// Controller preview: simulated seconds per wall-clock second. The 35 s "levels" script runs
// the 2.5 kHz position loop with 4 RK4 steps per period (87 500 periods) on core/torque's
// motorised model (rope geometry per evaluation, D-CONTROL-1).
#include <benchmark/benchmark.h>

#include "exo/common/asset_dir.hpp"
#include "exo/common/units.hpp"
#include "exo/control/motorised_assist_model.hpp"
#include "exo/control/preview.hpp"

namespace {
const exo::Wearer& benchWearer() {
  static const exo::Wearer w = exo::makeWearer({1.75, 70.0});
  return w;
}
}  // namespace

// One whole preview run of a built-in script on the torque model's motorised generator.
static void runScript(benchmark::State& state, const char* script) {
  const auto model = exo::control::makeDefaultAssistModel(
      benchWearer(), exo::assetSearchPath(EXOSTUDIO_ASSET_DIR));
  const exo::control::Script sc = exo::control::makeScript(script);
  exo::control::PreviewInputs in;
  in.wearer = benchWearer();
  in.mechanism = model.get();
  in.arm = sc.arm;
  in.switches = sc.switches;
  in.initial_mode = sc.initial_mode;
  in.duration_s = sc.duration_s;
  for (auto _ : state) benchmark::DoNotOptimize(exo::control::runPreview(in));
  state.counters["sim_s_per_s"] = benchmark::Counter(
      sc.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The "levels" script (35 s of level changes).
static void BM_PreviewLevels35s(benchmark::State& state) {
  runScript(state, "levels");
}
BENCHMARK(BM_PreviewLevels35s)->Unit(benchmark::kMillisecond);

// The "paper" script (420 s: capture, rod push, levels, reset) with its arm motion, so the
// rope state changes every control period.
static void BM_PreviewPaperScript(benchmark::State& state) {
  runScript(state, "paper");
}
BENCHMARK(BM_PreviewPaperScript)->Unit(benchmark::kMillisecond);

// One spring-force evaluation at a new arm angle (the rope state is recomputed).
static void BM_MotorisedSpringForce(benchmark::State& state) {
  const auto model = exo::control::makeDefaultAssistModel(
      benchWearer(), exo::assetSearchPath(EXOSTUDIO_ASSET_DIR));
  double theta = 0.3;
  for (auto _ : state) {
    theta = theta > 2.5 ? 0.3 : theta + 1e-3;
    benchmark::DoNotOptimize(model->calcSpringForce({0.0, exo::degToRad(-30.0), theta}));
  }
}
BENCHMARK(BM_MotorisedSpringForce)->Unit(benchmark::kNanosecond);

static void BM_LoopStability(benchmark::State& state) {
  const exo::control::DriveParams d;
  const exo::control::LoopParams p = exo::control::defaultLoopParams();
  for (auto _ : state) benchmark::DoNotOptimize(exo::control::calcLoopStability(d, p));
}
BENCHMARK(BM_LoopStability)->Unit(benchmark::kMicrosecond);
