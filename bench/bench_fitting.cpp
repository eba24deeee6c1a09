// One fit of the fitting page (core/fitting's fitDevice), which the page runs on every edit of
// its fields: one benchmark per device, and the three of "compare all three". Each iteration
// alternates between two task angles, so nothing is served from a cache a real edit would miss.
#include <benchmark/benchmark.h>

#include "exo/common/asset_dir.hpp"
#include "exo/common/units.hpp"
#include "exo/fitting/fit.hpp"

namespace {

exo::torque::Preset preset(const std::string& name) {
  return exo::torque::findPreset(name, exo::assetSearchPath(EXOSTUDIO_ASSET_DIR));
}

void BM_FitDevice(benchmark::State& state, const std::string& name) {
  const exo::torque::Preset p = preset(name);
  exo::fitting::FitRequest rq;
  rq.tool_mass_kg = 1.0;
  std::int64_t i = 0;
  for (auto _ : state) {
    rq.task_rad = exo::degToRad(i++ % 2 == 0 ? 110.0 : 115.0);
    benchmark::DoNotOptimize(exo::fitting::fitDevice(rq, p));
  }
}

void BM_FitAllThree(benchmark::State& state) {
  std::vector<exo::torque::Preset> all;
  for (const std::string& n : exo::fitting::fittingPresetNames()) all.push_back(preset(n));
  exo::fitting::FitRequest rq;
  std::int64_t i = 0;
  for (auto _ : state) {
    rq.task_rad = exo::degToRad(i++ % 2 == 0 ? 110.0 : 115.0);
    for (const auto& p : all) benchmark::DoNotOptimize(exo::fitting::fitDevice(rq, p));
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_FitDevice, motorised, std::string("motorised_hit_sase"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FitDevice, pulley, std::string("pulley_hit_pose"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FitDevice, spring_cam, std::string("spring_cam"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FitAllThree)->Unit(benchmark::kMillisecond);
