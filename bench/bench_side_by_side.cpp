// The four curves bench/numpy_baseline.py computes again in NumPy, with exactly the inputs of
// the CLI commands it checks them against (the shipped presets, the 0.1 deg grid of
// `--step-deg 0.1`, the 1.75 m 70 kg wearer with a 30 deg elbow and a 1 kg tool), through the
// same calls the studio and the CLI make (Mechanism::calcCurve, calcLoadCurve).
// Run the comparison: tools/bench.sh --compare (docs/decisions.md D-BENCH-1).
#include <benchmark/benchmark.h>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/preset.hpp"

namespace {
using namespace exo;

std::vector<double> cliGrid() {
  return makeAngleGrid(degToRad(0.1), kPi);  // exostudio-cli curve/load --step-deg 0.1
}

void presetCurve(benchmark::State& state, const char* name) {
  const torque::Preset preset = torque::findPreset(name, {EXOSTUDIO_ASSET_DIR});
  const auto mech = torque::makeMechanism(preset.mechanism);
  const std::vector<double> grid = cliGrid();
  if (!mech->calcCurve(preset.params, grid).valid()) state.SkipWithError("invalid preset");
  for (auto _ : state) benchmark::DoNotOptimize(mech->calcCurve(preset.params, grid));
}

void BM_SideBySideSpringCam(benchmark::State& state) {
  presetCurve(state, "spring_cam");
}
BENCHMARK(BM_SideBySideSpringCam)->Unit(benchmark::kMicrosecond);

void BM_SideBySidePulley(benchmark::State& state) {
  presetCurve(state, "pulley_hit_pose");
}
BENCHMARK(BM_SideBySidePulley)->Unit(benchmark::kMicrosecond);

void BM_SideBySideMotorised(benchmark::State& state) {
  presetCurve(state, "motorised_hit_sase");
}
BENCHMARK(BM_SideBySideMotorised)->Unit(benchmark::kMicrosecond);

// exostudio-cli load --height 1.75 --weight 70 --elbow-deg 30 --tool-kg 1 --step-deg 0.1
void BM_SideBySideLoad(benchmark::State& state) {
  const Wearer w = makeWearer({1.75, 70.0});
  LoadCase load;
  load.elbow_flexion_rad = degToRad(30.0);
  load.tool_mass_kg = 1.0;
  const std::vector<double> grid = cliGrid();
  for (auto _ : state) benchmark::DoNotOptimize(calcLoadCurve(w, load, grid));
}
BENCHMARK(BM_SideBySideLoad)->Unit(benchmark::kMicrosecond);

}  // namespace
