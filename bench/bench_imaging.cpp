// Imaging: measuring one photo (read, detect three markers, angles) at two picture sizes, and
// the marker sheet's drawing (layout and marker cells; painting it is Qt's, in widgets). The photos
// are synthetic side views written once to the temp dir.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "exo/common/units.hpp"
#include "exo/imaging/marker_sheet_drawing.hpp"
#include "exo/imaging/measure_media.hpp"
#include "exo/imaging/synthetic_view.hpp"

namespace {
std::string photo(int width, int height, double px_per_m) {
  exo::imaging::SyntheticScene s;
  s.width_px = width;
  s.height_px = height;
  s.px_per_m = px_per_m;
  s.shoulder_px = {width / 2.0, height * 0.42};
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("exo_bench_side_" + std::to_string(width) + ".png"))
                               .string();
  exo::imaging::writeSyntheticPhoto(path, s, {exo::degToRad(100.0), exo::degToRad(40.0)});
  return path;
}
}  // namespace

static void BM_MeasurePhoto(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = w * 3 / 4;
  const std::string path = photo(w, h, 800.0 * w / 1280.0);
  for (auto _ : state) benchmark::DoNotOptimize(exo::imaging::measurePhoto(path, {}));
  std::filesystem::remove(path);
}
BENCHMARK(BM_MeasurePhoto)->Arg(640)->Arg(1280)->Arg(1920)->Unit(benchmark::kMillisecond);

static void BM_MarkerSheetDrawing(benchmark::State& state) {
  exo::imaging::MarkerSheetSpec spec;
  for (auto _ : state) benchmark::DoNotOptimize(exo::imaging::calcMarkerSheetDrawing(spec));
}
BENCHMARK(BM_MarkerSheetDrawing)->Unit(benchmark::kMicrosecond);
