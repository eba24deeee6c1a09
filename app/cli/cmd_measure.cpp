// exostudio-cli measure: shoulder and elbow flexion from a side-view photo or video with ArUco
// markers on trunk, upper arm and forearm; from a video also the range of motion (maximum) and
// the held task angle (SPEC 4.3's 1 s window rule); --points: the manual three-point fallback.

#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/hold_window.hpp"
#include "exo/common/units.hpp"
#include "exo/imaging/joint_angles.hpp"
#include "exo/imaging/measure_media.hpp"
#include "marker_flags.hpp"
#include "output.hpp"

namespace exo::cli {
namespace {

using namespace exo::imaging;

struct MeasureFlags {
  std::string file;
  MarkerFlags markers;
  bool rectify = false;
  double fps = 0.0;
  std::vector<double> points;
  std::string joint = "shoulder";
  OutputFlags out;
};

nlohmann::json optDeg(const std::optional<double>& rad) {
  return rad ? nlohmann::json(radToDeg(*rad)) : nlohmann::json(nullptr);
}

std::string textDeg(const std::optional<double>& rad) {
  return rad ? formatFixed(radToDeg(*rad), 1) + " deg" : std::string("not measured");
}

nlohmann::json inputsJson(const MeasureFlags& f, const MarkerSetup& setup) {
  nlohmann::json in = markerSetupJson(setup);
  in["file"] = f.file;
  in["rectify"] = f.rectify;
  in["fps"] = f.fps > 0.0 ? nlohmann::json(f.fps) : nlohmann::json(nullptr);
  return in;
}

void runPoints(const MeasureFlags& f, const MarkerSetup& setup) {
  if (f.points.size() != 6)
    throw InputError("points", "Points (points) need 6 numbers x1,y1,x2,y2,x3,y3 (px), got " +
                                   std::to_string(f.points.size()));
  if (f.joint != "shoulder" && f.joint != "elbow")
    throw InputError("joint", "Joint (joint) = \"" + f.joint +
                                  "\" is not accepted: expected \"shoulder\" or \"elbow\"");
  const PhotoSize size = readPhotoSize(f.file);
  std::array<Vec2, 3> p;
  for (std::size_t i = 0; i < 3; ++i) {
    requireInRange("Point " + std::to_string(i + 1) + " x", "points", f.points[2 * i], 0.0,
                   size.width_px - 1.0, "px");
    requireInRange("Point " + std::to_string(i + 1) + " y", "points", f.points[2 * i + 1], 0.0,
                   size.height_px - 1.0, "px");
    p[i] = {f.points[2 * i], f.points[2 * i + 1]};
  }
  const double vertex = calcThreePointAngle(p[0], p[1], p[2]);
  const double flexion = f.joint == "shoulder"
                             ? calcShoulderFromPoints(p[0], p[1], p[2], setup.facing)
                             : calcElbowFromPoints(p[0], p[1], p[2], setup.facing);
  if (f.out.json) {
    nlohmann::json j;
    j["command"] = "measure";
    j["inputs"] = inputsJson(f, setup);
    j["inputs"]["points_px"] = f.points;
    j["inputs"]["joint"] = f.joint;
    j["kind"] = "points";
    j["vertex_angle_deg"] = radToDeg(vertex);
    j[f.joint + "_deg"] = radToDeg(flexion);
    printJson(j);
    return;
  }
  std::cout << "Angle at point 2: " << formatFixed(radToDeg(vertex), 1) << " deg\n"
            << (f.joint == "shoulder" ? "Shoulder flexion (hip, shoulder, elbow): "
                                      : "Elbow flexion (shoulder, elbow, wrist): ")
            << formatFixed(radToDeg(flexion), 1) << " deg (facing " << toString(setup.facing)
            << ")\n";
}

nlohmann::json markersJson(const FrameMeasurement& fr, const MarkerSetup& setup) {
  nlohmann::json ms = nlohmann::json::array();
  for (int i = 0; i < kMarkedSegmentCount; ++i) {
    const auto& q = fr.markers[static_cast<std::size_t>(i)];
    nlohmann::json m = {{"segment", toString(static_cast<MarkedSegment>(i))},
                        {"id", setup.ids[static_cast<std::size_t>(i)]},
                        {"found", q.has_value()}};
    if (q) {
      nlohmann::json c = nlohmann::json::array();
      for (const auto& p : q->corners) c.push_back({p.x, p.y});
      m["corners_px"] = c;
      m["side_px"] = calcMarkerSide(*q);
    }
    ms.push_back(m);
  }
  return ms;
}

nlohmann::json missingJson(const std::vector<MarkedSegment>& missing) {
  nlohmann::json a = nlohmann::json::array();
  for (auto s : missing) a.push_back(toString(s));
  return a;
}

void runPhoto(const MeasureFlags& f, const MeasureOptions& opt) {
  const PhotoMeasurement m = measurePhoto(f.file, opt);
  const FrameMeasurement& fr = m.frame;
  if (!fr.shoulder_rad && !fr.elbow_rad) {
    std::string msg =
        "no angle can be measured in \"" + f.file + "\": " + describeMissing(fr, opt.setup);
    if (!m.other_dictionaries.empty()) {
      msg += "; markers of another dictionary are in the picture:";
      for (const auto& d : m.other_dictionaries) msg += " " + d;
      msg += " (use --dict)";
    }
    throw InputError("markers", msg);
  }
  const std::string missing = describeMissing(fr, opt.setup);
  writeCsvIfAsked(f.out,
                  fr.complete()
                      ? CsvTable{{"time_s", "shoulder_deg", "elbow_deg"},
                                 {{0.0}, {radToDeg(*fr.shoulder_rad)}, {radToDeg(*fr.elbow_rad)}}}
                  : fr.shoulder_rad
                      ? CsvTable{{"time_s", "shoulder_deg"}, {{0.0}, {radToDeg(*fr.shoulder_rad)}}}
                      : CsvTable{{"time_s", "elbow_deg"}, {{0.0}, {radToDeg(*fr.elbow_rad)}}});
  if (!missing.empty()) std::cerr << "warning: " << missing << '\n';
  if (f.out.json) {
    nlohmann::json j;
    j["command"] = "measure";
    j["inputs"] = inputsJson(f, opt.setup);
    j["kind"] = "photo";
    j["width_px"] = m.width_px;
    j["height_px"] = m.height_px;
    j["shoulder_deg"] = optDeg(fr.shoulder_rad);
    j["elbow_deg"] = optDeg(fr.elbow_rad);
    j["markers"] = markersJson(fr, opt.setup);
    j["missing"] = missingJson(fr.missing());
    j["message"] = missing;
    printJson(j);
    return;
  }
  std::cout << "Photo " << f.file << " (" << m.width_px << " x " << m.height_px << " px), "
            << opt.setup.dictionary << ", facing " << toString(opt.setup.facing) << '\n'
            << "Shoulder flexion: " << textDeg(fr.shoulder_rad) << '\n'
            << "Elbow flexion:    " << textDeg(fr.elbow_rad) << '\n';
}

void runVideo(const MeasureFlags& f, const MeasureOptions& opt) {
  const VideoMeasurement v = measureVideo(f.file, opt);
  const std::size_t n = v.time_s.size();
  // CSV: the frames with the shoulder measured; elbow_deg only when every such frame has it.
  const CsvTable table = makeVideoAngleTable(v);
  const bool elbow_everywhere = table.columns.size() == 3;
  writeCsvIfAsked(f.out, table);
  const std::string warning = describeMissingMarkers(v, opt.setup);
  if (!warning.empty()) std::cerr << "warning: " << warning << '\n';
  if (!elbow_everywhere && !f.out.csv_path.empty())
    std::cerr << "warning: the CSV has no elbow_deg column: the forearm marker is missing in some "
                 "frames where the shoulder was measured\n";
  if (f.out.json) {
    nlohmann::json j;
    j["command"] = "measure";
    j["inputs"] = inputsJson(f, opt.setup);
    j["kind"] = "video";
    j["fps"] = v.fps;
    j["width_px"] = v.width_px;
    j["height_px"] = v.height_px;
    j["frame_count"] = n;
    j["frames_measured"] = v.shoulder.time_s.size();
    j["frames_missing"] = {{"trunk", v.frames_missing[0]},
                           {"upper_arm", v.frames_missing[1]},
                           {"forearm", v.frames_missing[2]}};
    j["rom"] = {{"shoulder_max_deg", radToDeg(v.shoulder_max.angle_rad)},
                {"shoulder_max_time_s", v.shoulder_max.time_s},
                {"elbow_max_deg", v.elbow_max ? nlohmann::json(radToDeg(v.elbow_max->angle_rad))
                                              : nlohmann::json(nullptr)},
                {"elbow_max_time_s",
                 v.elbow_max ? nlohmann::json(v.elbow_max->time_s) : nlohmann::json(nullptr)}};
    if (v.held)
      j["task"] = {{"angle_deg", radToDeg(v.held->mean_rad)},
                   {"window_start_s", v.held->start_s},
                   {"window_s", 1.0},
                   {"spread_deg", radToDeg(v.held->spread_rad)},
                   {"rule", "first 1 s window with max - min < 10 deg (SPEC 4.3)"}};
    else
      j["task"] = nullptr;
    nlohmann::json sh = nlohmann::json::array(), el = nlohmann::json::array();
    for (std::size_t i = 0; i < n; ++i) {
      sh.push_back(optDeg(v.shoulder_rad[i]));
      el.push_back(optDeg(v.elbow_rad[i]));
    }
    j["trajectory"] = {{"time_s", toJsonArray(v.time_s)}, {"shoulder_deg", sh}, {"elbow_deg", el}};
    j["message"] = warning;
    printJson(j);
    return;
  }
  std::cout << "Video " << f.file << " (" << v.width_px << " x " << v.height_px << " px, " << n
            << " frames at " << formatNumber(v.fps) << " fps), " << opt.setup.dictionary
            << ", facing " << toString(opt.setup.facing) << "\n\n";
  std::printf("%9s %13s %10s\n", "time_s", "shoulder_deg", "elbow_deg");
  for (std::size_t i = 0; i < n; ++i)
    std::printf("%9.3f %13s %10s\n", v.time_s[i],
                v.shoulder_rad[i] ? formatFixed(radToDeg(*v.shoulder_rad[i]), 2).c_str() : "-",
                v.elbow_rad[i] ? formatFixed(radToDeg(*v.elbow_rad[i]), 2).c_str() : "-");
  std::cout << "\nRange of motion (maximum shoulder flexion): "
            << formatFixed(radToDeg(v.shoulder_max.angle_rad), 1) << " deg at "
            << formatFixed(v.shoulder_max.time_s, 2) << " s\n";
  if (v.elbow_max)
    std::cout << "Maximum elbow flexion: " << formatFixed(radToDeg(v.elbow_max->angle_rad), 1)
              << " deg at " << formatFixed(v.elbow_max->time_s, 2) << " s\n";
  if (v.held)
    std::cout << "Task angle (first " << describeHoldRule() << ", from "
              << formatFixed(v.held->start_s, 2)
              << " s): " << formatFixed(radToDeg(v.held->mean_rad), 1) << " deg\n";
  else
    std::cout << "Task angle: none (no " << describeHoldRule() << ")\n";
}

void runMeasure(const MeasureFlags& f) {
  checkFiles(csvOutput(f.out), {{"FILE", f.file}}, f.out.json);
  const MarkerSetup setup = makeMarkerSetup(f.markers);
  if (!f.points.empty()) return runPoints(f, setup);
  MeasureOptions opt;
  opt.setup = setup;
  opt.rectify = f.rectify;
  opt.fps = f.fps;
  if (probeMedia(f.file) == MediaKind::Photo)
    runPhoto(f, opt);
  else
    runVideo(f, opt);
}

void registerMeasure(CLI::App& app) {
  static MeasureFlags flags;
  auto* cmd = app.add_subcommand(
      "measure", "Shoulder and elbow flexion from a side-view photo or video with ArUco markers");
  cmd->add_option("FILE", flags.file, "Photo (PNG, JPEG, ...) or video (AVI, MP4, ...)")
      ->required();
  addMarkerFlags(cmd, flags.markers, true);
  cmd->add_flag(
      "--rectify", flags.rectify,
      "Undo a tilted camera from the markers' square shape; for markers on flat plates, not on "
      "round arms (docs/decisions.md D-IMAGING-3)");
  // No metadata: the override's range and the pixel range are stated here once (D-BAD-CLI-2);
  // the photo's own size is checked with the points (runPoints).
  addNumberOption(cmd, "--fps", flags.fps, {"Video frame rate", 0.1, 1000.0, "1/s", ""},
                  "Frame rate of the video (1/s); default: the file's own")
      ->default_str("");
  addNumberListOption(
      cmd, "--points", flags.points,
      {"Point coordinate", 0.0, 65535.0, "px", " (and inside the photo)"},
      "Manual fallback: x1,y1,x2,y2,x3,y3 (px) picked on the photo; the angle at point 2");
  cmd->add_option(
         "--joint", flags.joint,
         "With --points: shoulder (hip, shoulder, elbow) or elbow (shoulder, elbow, wrist)")
      ->capture_default_str();
  addOutputFlags(cmd, flags.out);
  cmd->callback([] { runMeasure(flags); });
}

}  // namespace
EXO_CLI_COMMAND(measure, registerMeasure);
}  // namespace exo::cli
