// exostudio-cli markers: the printable ArUco marker sheet (PDF, SVG or PNG; A4 or Letter), and
// synthetic demo inputs for `measure` (a side-view photo at given angles, a video of a known
// motion). The sheet is painted by widgets with QPainter on an offscreen QApplication, so no
// display is needed.

#include <iostream>

#include "command.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/hold_window.hpp"
#include "exo/common/page_size.hpp"
#include "exo/common/units.hpp"
#include "exo/imaging/marker_params.hpp"
#include "exo/imaging/marker_sheet.hpp"
#include "exo/imaging/synthetic_view.hpp"
#include "exo/widgets/marker_sheet_page.hpp"
#include "exo/widgets/offscreen_app.hpp"
#include "marker_flags.hpp"
#include "output.hpp"

namespace exo::cli {
namespace {

struct MarkersFlags {
  std::string output;
  double size_mm = 50.0;
  std::string page = "a4";
  std::vector<int> ids;  // empty = the three setup ids
  MarkerFlags markers;
  std::string demo_photo, demo_video;
  double shoulder_deg = 90.0, elbow_deg = 30.0;
  double max_deg = 160.0, task_deg = 95.0, fps = 25.0;
  bool json = false;
};

void runMarkers(const MarkersFlags& f) {
  std::vector<NamedFile> outputs;
  for (const NamedFile& o : std::vector<NamedFile>{
           {"-o", f.output}, {"--demo-photo", f.demo_photo}, {"--demo-video", f.demo_video}})
    if (!o.path.empty()) {
      if (o.path == "-")  // images and PDF are not sent to a terminal
        throw InputError(o.flag, o.flag + " needs a file name: '-' (standard output) is for text");
      outputs.push_back(o);
    }
  checkFiles(outputs, {}, f.json);
  if (f.output.empty() && f.demo_photo.empty() && f.demo_video.empty())
    throw InputError("output",
                     "nothing to write: give -o SHEET.pdf|.svg|.png, --demo-photo FILE or "
                     "--demo-video FILE");
  const imaging::MarkerSetup setup = makeMarkerSetup(f.markers);
  const PageSize page = parsePageSize(f.page);
  nlohmann::json j;
  j["command"] = "markers";
  j["inputs"] = markerSetupJson(setup);
  if (!f.output.empty()) {
    imaging::MarkerSheetSpec spec;
    spec.dictionary = setup.dictionary;
    spec.ids = f.ids.empty() ? std::vector<int>(setup.ids.begin(), setup.ids.end()) : f.ids;
    spec.marker_m = f.size_mm / 1000.0;
    spec.page = page;
    spec.setup = setup;
    const auto layout = [&spec] {
      try {
        return imaging::calcMarkerSheetLayout(spec);
      } catch (const InputError& e) {  // the core names the fields; the flags that give them
        throw InputError(e.field(), std::string(e.what()) + " [--ids, --size-mm]");
      }
    }();
    widgets::ensureOffscreenApp();
    widgets::writeMarkerSheet(f.output, spec);
    j["inputs"]["output"] = f.output;
    j["inputs"]["size_mm"] = f.size_mm;
    j["inputs"]["page"] = toString(spec.page);
    nlohmann::json ms = nlohmann::json::array();
    for (const auto& m : layout.markers)
      ms.push_back(
          {{"id", m.id}, {"label", m.label}, {"x_mm", m.x_m * 1000.0}, {"y_mm", m.y_m * 1000.0}});
    j["sheet"] = {{"file", f.output},
                  {"page", toLabel(layout.page)},
                  {"page_width_mm", layout.page_width_m * 1000.0},
                  {"page_height_mm", layout.page_height_m * 1000.0},
                  {"marker_size_mm", f.size_mm},
                  {"markers", ms}};
    if (!f.json)
      std::cout << "Wrote " << layout.markers.size() << " " << setup.dictionary << " markers of "
                << formatNumber(f.size_mm) << " mm to " << f.output << " (" << toLabel(layout.page)
                << "; print at 100 %, check the 100 mm bar)\n";
  }
  imaging::SyntheticScene scene;
  scene.setup = setup;
  if (!f.demo_photo.empty()) {
    imaging::writeSyntheticPhoto(f.demo_photo, scene,
                                 {degToRad(f.shoulder_deg), degToRad(f.elbow_deg)});
    j["inputs"]["demo_photo"] = f.demo_photo;
    j["demo_photo"] = {
        {"file", f.demo_photo}, {"shoulder_deg", f.shoulder_deg}, {"elbow_deg", f.elbow_deg}};
    if (!f.json)
      std::cout << "Wrote a demo side view at shoulder " << formatNumber(f.shoulder_deg)
                << " deg, elbow " << formatNumber(f.elbow_deg) << " deg to " << f.demo_photo
                << '\n';
  }
  if (!f.demo_video.empty()) {
    const auto motion = imaging::makeDemoMotion(f.fps, degToRad(f.max_deg), degToRad(f.task_deg));
    imaging::writeSyntheticVideo(f.demo_video, scene, motion, f.fps);
    std::vector<double> t, sh;
    for (std::size_t i = 0; i < motion.size(); ++i) {
      t.push_back(static_cast<double>(i) / f.fps);
      sh.push_back(motion[i].shoulder_rad);
    }
    const auto held = findHeldWindow(t, sh);
    j["inputs"]["demo_video"] = f.demo_video;
    j["demo_video"] = {{"file", f.demo_video},
                       {"fps", f.fps},
                       {"frames", motion.size()},
                       {"max_deg", f.max_deg},
                       {"task_deg", held ? radToDeg(held->mean_rad) : f.task_deg},
                       {"task_window_start_s", held ? held->start_s : 3.0}};
    if (!f.json)
      std::cout << "Wrote a demo video (" << motion.size() << " frames at " << formatNumber(f.fps)
                << " fps, maximum " << formatNumber(f.max_deg) << " deg, held at "
                << formatNumber(f.task_deg) << " deg from 2.5 s) to " << f.demo_video << '\n';
  }
  if (f.json) printJson(j);
}

void registerMarkers(CLI::App& app) {
  static MarkersFlags flags;
  auto* cmd = app.add_subcommand(
      "markers",
      "Printable ArUco marker sheet (PDF/SVG/PNG, A4 or Letter, exact size) and demo inputs for "
      "measure");
  cmd->add_option("-o,--output", flags.output,
                  "Marker sheet to write: FILE.pdf, FILE.svg or FILE.png (300 dpi)");
  cmd->add_option("--page", flags.page, "Paper of the marker sheet: a4 (default) or letter");
  addNumberOption(cmd, "--size-mm", flags.size_mm, rangeOf(imaging::markerSizeParam()),
                  "Marker size: edge of the black square (mm)");
  addIntegerListOption(cmd, "--ids", flags.ids, markerIdRange("Marker id"),
                       "Marker ids on the sheet, e.g. 0,1,2 (default: the three segment ids)");
  addMarkerFlags(cmd, flags.markers, true);
  cmd->add_option("--demo-photo", flags.demo_photo,
                  "Also write a synthetic side view (PNG/JPEG) with the markers");
  // No metadata for the demo inputs: their ranges are stated here once (D-BAD-CLI-2).
  addNumberOption(cmd, "--shoulder-deg", flags.shoulder_deg,
                  {"Demo shoulder flexion", -30.0, 180.0, "deg", ""},
                  "Shoulder flexion of the demo photo (deg)");
  addNumberOption(cmd, "--elbow-deg", flags.elbow_deg,
                  {"Demo elbow flexion", 0.0, 120.0, "deg", ""},
                  "Elbow flexion of the demo photo (deg)");
  cmd->add_option("--demo-video", flags.demo_video,
                  "Also write a synthetic MJPG AVI of the demo motion (raise, hold, lower; 6 s)");
  const imaging::DemoMotionRanges demo = imaging::demoMotionRanges();
  addNumberOption(cmd, "--max-deg", flags.max_deg,
                  {"Demo maximum angle", demo.max_lo_deg, demo.max_hi_deg, "deg", ""},
                  "Highest shoulder flexion of the demo video (deg)");
  addNumberOption(cmd, "--task-deg", flags.task_deg,
                  {"Demo task angle", demo.task_lo_deg, demo.max_hi_deg - demo.task_margin_deg,
                   "deg", " (and " + formatNumber(demo.task_margin_deg) + " deg below --max-deg)"},
                  "Held shoulder flexion of the demo video (deg)");
  addNumberOption(cmd, "--fps", flags.fps,
                  {"Video frame rate", demo.fps_lo, demo.fps_hi, "1/s", ""},
                  "Frame rate of the demo video (1/s)");
  cmd->add_flag("--json", flags.json, "Print one JSON object instead of text");
  cmd->callback([] { runMarkers(flags); });
}

}  // namespace
EXO_CLI_COMMAND(markers, registerMarkers);
}  // namespace exo::cli
