// The studio's whole recompute after one edit (core/project's Results::update, which the
// studio's document runs on every undo step): one benchmark per kind of edit. Target (issue
// "one rule in one place"): at most 2 ms each, so the 16 ms frame goes to drawing. Each
// iteration alternates between two values of the edited field, so nothing is served from a
// cache that a real edit would miss.
#include <benchmark/benchmark.h>

#include "exo/common/asset_dir.hpp"
#include "exo/common/units.hpp"
#include "exo/project/results.hpp"

namespace {

const std::vector<exo::torque::Preset>& presets() {
  static const std::vector<exo::torque::Preset> p = [] {
    std::vector<exo::torque::Preset> out;
    for (const char* name : {"pulley_hit_pose", "motorised_hit_sase", "spring_cam"})
      out.push_back(exo::torque::findPreset(name, exo::assetSearchPath(EXOSTUDIO_ASSET_DIR)));
    return out;
  }();
  return p;
}

exo::project::Project projectWith(const std::string& preset_name) {
  exo::project::Project p;
  for (const auto& preset : presets())
    if (preset.name == preset_name)
      p.mechanism = exo::project::ProjectMechanism{preset.mechanism, preset.name, {}};
  return p;
}

// One edit per iteration: `edit(project, i)` changes one field to one of two values.
template <class Edit>
void runEdits(benchmark::State& state, const std::string& preset, Edit edit) {
  exo::project::Results r(&presets());
  exo::project::Project p = projectWith(preset);
  r.update(p);
  std::int64_t i = 0;
  for (auto _ : state) {
    edit(p, i++);
    r.update(p);
    benchmark::DoNotOptimize(r.mechanism().metrics.peak.torque_Nm);
  }
}

void stature(exo::project::Project& p, std::int64_t i) {
  p.wearer.height_m = i % 2 ? 1.80 : 1.75;
}
void beta(exo::project::Project& p, std::int64_t i) {
  p.mechanism->params["beta"] = exo::degToRad(i % 2 ? 5.0 : 6.0);
}
void romPitch(exo::project::Project& p, std::int64_t i) {
  p.rom_design.phi_rad = exo::degToRad(i % 2 ? 15.0 : 14.5);
}
void gain(exo::project::Project& p, std::int64_t i) {
  p.controller["kp_A_per_rad"] = i % 2 ? 1.0 : 1.1;
}

}  // namespace

static void BM_EditStature_Pulley(benchmark::State& s) {
  runEdits(s, "pulley_hit_pose", stature);
}
static void BM_EditStature_Motorised(benchmark::State& s) {
  runEdits(s, "motorised_hit_sase", stature);
}
static void BM_EditBeta_Pulley(benchmark::State& s) {
  runEdits(s, "pulley_hit_pose", beta);
}
static void BM_EditBeta_Motorised(benchmark::State& s) {
  runEdits(s, "motorised_hit_sase", beta);
}
static void BM_EditRomPitch(benchmark::State& s) {
  runEdits(s, "pulley_hit_pose", romPitch);
}
static void BM_EditGain(benchmark::State& s) {
  runEdits(s, "motorised_hit_sase", gain);
}
BENCHMARK(BM_EditStature_Pulley)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EditStature_Motorised)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EditBeta_Pulley)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EditBeta_Motorised)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EditRomPitch)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EditGain)->Unit(benchmark::kMillisecond);
