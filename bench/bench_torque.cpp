// Torque generators (issue 3 targets on the 2-core machines): one 1801-sample spring-cam curve
// (< 100 us), one full sensitivity set (< 2 ms), one fit (< 0.5 s), one 50 x 50 population grid
// (< 50 ms). Run: tools/bench.sh --benchmark_filter=Torque
#include <benchmark/benchmark.h>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/inverse.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/torque/population.hpp"
#include "exo/torque/spring_cam.hpp"

namespace {
using namespace exo;
using namespace exo::torque;

void BM_TorqueSpringCamCurve1801(benchmark::State& state) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues p = m->defaults();
  const auto grid = makeAngleGrid(degToRad(0.1), kPi);
  for (auto _ : state) benchmark::DoNotOptimize(m->calcCurve(p, grid));
}
BENCHMARK(BM_TorqueSpringCamCurve1801)->Unit(benchmark::kMicrosecond);

void BM_TorqueSpringCamSensitivities(benchmark::State& state) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues p = m->defaults();
  for (auto _ : state) benchmark::DoNotOptimize(calcSensitivities(*m, p));
}
BENCHMARK(BM_TorqueSpringCamSensitivities)->Unit(benchmark::kMillisecond);

// Three geometric parameters from a perturbed start to a 91-point model curve.
void BM_TorqueSpringCamFit(benchmark::State& state) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues truth = m->defaults();
  FitTarget t;
  for (double d = 0.0; d <= 180.0; d += 2.0) t.theta_rad.push_back(degToRad(d));
  t.torque_Nm = m->calcCurve(truth, t.theta_rad).torque_Nm;
  ParamValues start = truth;
  start[kCamR] *= 1.06;
  start[kRollerW] *= 0.96;
  start[kCavityL0] *= 1.1;
  for (auto _ : state) benchmark::DoNotOptimize(fitParams(*m, start, {"r", "w", "l0"}, t));
}
BENCHMARK(BM_TorqueSpringCamFit)->Unit(benchmark::kMillisecond);

void BM_TorquePopulation50x50(benchmark::State& state) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues p = m->defaults();
  PopulationGrid g;
  g.height_count = 50;
  g.mass_count = 50;
  g.load.task_angle_rad = degToRad(110.0);
  for (auto _ : state) benchmark::DoNotOptimize(calcPopulation(*m, p, g));
}
BENCHMARK(BM_TorquePopulation50x50)->Unit(benchmark::kMillisecond);
}  // namespace
