// A synthetic side view for demos and tests.
//
// Geometry: segment directions are the hanging direction (0, 1) turned forward by the
// segment's absolute angle: the trunk by its lean, the upper arm by lean + shoulder flexion,
// the forearm by that + elbow flexion (SPEC 3's "forearm at theta + phi"). Forward is +x for
// a wearer facing right and -x facing left. Each marker is placed with its printed y axis
// along its segment's distal direction (D-IMAGING-1): at mid upper arm, at mid forearm, and
// on the trunk at 55 % of its length, 9 cm behind the trunk axis, out of the hanging arm's way.
//
// Rendering: a marker is drawn by warping OpenCV's marker image (32 px per cell) into a 4x
// supersampled patch and averaging it down (INTER_AREA), so its edges are anti-aliased like a
// camera's. Pixel centres are at integer coordinates; a 4x pixel X maps to (X + 0.5)/4 - 0.5.

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <stdexcept>

#include "cv_imaging.hpp"
#include "exo/common/check.hpp"
#include "exo/common/units.hpp"

namespace exo::imaging {

SyntheticScene makeSmallScene() {
  SyntheticScene s;
  s.width_px = 800;
  s.height_px = 600;
  s.px_per_m = 500.0;
  s.marker_m = 0.08;
  s.shoulder_px = {400.0, 270.0};
  return s;
}
namespace {

constexpr int kSuper = 4;        // supersampling factor of the marker patches
constexpr int kSourceCell = 32;  // px per cell of the marker source image

Vec2 direction(const SyntheticScene& s, double angle_rad) {
  const double fwd = s.setup.facing == Facing::Right ? 1.0 : -1.0;
  return {fwd * std::sin(angle_rad), std::cos(angle_rad)};
}
Vec2 add(Vec2 p, Vec2 d, double k) {
  return {p.x + k * d.x, p.y + k * d.y};
}
cv::Point2d cvp(Vec2 p) {
  return {p.x, p.y};
}

struct Placement {
  Vec2 centre;  // px
  Vec2 axis;    // unit distal direction = marker y axis
};

std::array<Placement, kMarkedSegmentCount> placeMarkers(const SyntheticScene& s,
                                                        const JointAngles& a) {
  const Vec2 t = direction(s, s.trunk_lean_rad);
  const Vec2 u = direction(s, s.trunk_lean_rad + a.shoulder_rad);
  const Vec2 f = direction(s, s.trunk_lean_rad + a.shoulder_rad + a.elbow_rad);
  const Vec2 backward = direction(s, s.trunk_lean_rad - kPi / 2.0);
  const double k = s.px_per_m;
  const Vec2 elbow = add(s.shoulder_px, u, k * s.upper_arm_m);
  return {Placement{add(add(s.shoulder_px, t, 0.55 * k * s.trunk_m), backward, 0.09 * k), t},
          Placement{add(s.shoulder_px, u, 0.5 * k * s.upper_arm_m), u},
          Placement{add(elbow, f, 0.5 * k * s.forearm_m), f}};
}

void checkScene(const SyntheticScene& s) {
  requireInRange("Synthetic image width", "width_px", s.width_px, 64, 8192, "px");
  requireInRange("Synthetic image height", "height_px", s.height_px, 64, 8192, "px");
  requirePositive("Synthetic image scale", "px_per_m", s.px_per_m, "px/m");
  requirePositive("Marker size", "marker_m", s.marker_m, "m");
  requirePositive("Trunk length", "trunk_m", s.trunk_m, "m");
  requirePositive("Upper-arm length", "upper_arm_m", s.upper_arm_m, "m");
  requirePositive("Forearm length", "forearm_m", s.forearm_m, "m");
  checkMarkerSetup(s.setup);
}

// Marker source image: black square of (bits + 2) cells plus a one-cell white margin.
cv::Mat markerSource(const std::string& dictionary, int id, int& cells_out) {
  const cv::Mat cells = getMarkerCells(dictionary, id);
  cells_out = cells.rows;  // bits + 2
  cv::Mat big;
  cv::resize(cells, big, {}, kSourceCell, kSourceCell, cv::INTER_NEAREST);
  cv::Mat framed;
  cv::copyMakeBorder(big, framed, kSourceCell, kSourceCell, kSourceCell, kSourceCell,
                     cv::BORDER_CONSTANT, cv::Scalar(255));
  return framed;
}

// Source (marker image) -> scene (1x px) affine map for one placement.
cv::Matx23d sourceToScene(const Placement& p, double marker_px, int cells, int source_size) {
  const double s = marker_px / (cells * kSourceCell);
  const double c0 = (source_size - 1) / 2.0;
  const Vec2 d = p.axis, e{d.y, -d.x};  // x axis = y axis turned back a quarter turn
  // p_scene = centre + s * ((u - c0) e + (v - c0) d)
  return {s * e.x, s * d.x, p.centre.x - s * c0 * (e.x + d.x),
          s * e.y, s * d.y, p.centre.y - s * c0 * (e.y + d.y)};
}

void drawMarker(cv::Mat& scene, const std::string& dictionary, int id, const Placement& p,
                double marker_px) {
  int cells = 0;
  const cv::Mat src = markerSource(dictionary, id, cells);
  const cv::Matx23d A = sourceToScene(p, marker_px, cells, src.cols);
  // Bounding box of the marker with its margin in the scene.
  const double half = 0.5 * marker_px * (cells + 2.0) / cells * std::sqrt(2.0) + 2.0;
  const int x0 = static_cast<int>(std::floor(p.centre.x - half));
  const int y0 = static_cast<int>(std::floor(p.centre.y - half));
  const int side = static_cast<int>(std::ceil(2.0 * half)) + 1;
  // Scene 1x (x, y) -> patch 4x: X = kSuper (x - x0 + 0.5) - 0.5.
  const double k = kSuper;
  const cv::Matx23d B{k * A(0, 0), k * A(0, 1), k * (A(0, 2) - x0 + 0.5) - 0.5,
                      k * A(1, 0), k * A(1, 1), k * (A(1, 2) - y0 + 0.5) - 0.5};
  const cv::Size big{side * kSuper, side * kSuper};
  cv::Mat patch, mask;
  cv::warpAffine(src, patch, B, big, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::warpAffine(cv::Mat(src.size(), CV_8U, cv::Scalar(255)), mask, B, big, cv::INTER_LINEAR,
                 cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat small_patch, small_mask;
  cv::resize(patch, small_patch, {side, side}, 0, 0, cv::INTER_AREA);
  cv::resize(mask, small_mask, {side, side}, 0, 0, cv::INTER_AREA);
  for (int r = 0; r < side; ++r) {
    const int y = y0 + r;
    if (y < 0 || y >= scene.rows) continue;
    for (int c = 0; c < side; ++c) {
      const int x = x0 + c;
      if (x < 0 || x >= scene.cols) continue;
      const double alpha = small_mask.at<uchar>(r, c) / 255.0;
      const double v = small_patch.at<uchar>(r, c);
      auto& px = scene.at<cv::Vec3b>(y, x);
      for (int ch = 0; ch < 3; ++ch)
        px[ch] = cv::saturate_cast<uchar>(alpha * v + (1.0 - alpha) * px[ch]);
    }
  }
}

void drawLimb(cv::Mat& img, Vec2 a, Vec2 b, double width_px, const cv::Scalar& colour) {
  cv::line(img, cvp(a), cvp(b), colour, std::max(1, static_cast<int>(std::lround(width_px))),
           cv::LINE_AA);
}

}  // namespace

std::array<std::array<Vec2, 4>, kMarkedSegmentCount> calcSyntheticMarkerCorners(
    const SyntheticScene& scene, const JointAngles& angles) {
  std::array<std::array<Vec2, 4>, kMarkedSegmentCount> out{};
  const auto places = placeMarkers(scene, angles);
  const double h = 0.5 * scene.marker_m * scene.px_per_m;
  for (std::size_t i = 0; i < places.size(); ++i) {
    const Vec2 c = places[i].centre, d = places[i].axis, e{d.y, -d.x};
    const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};  // TL, TR, BR, BL
    for (std::size_t k = 0; k < 4; ++k)
      out[i][k] = {c.x + h * (sx[k] * e.x + sy[k] * d.x), c.y + h * (sx[k] * e.y + sy[k] * d.y)};
  }
  return out;
}

cv::Mat renderSideView(const SyntheticScene& s, const JointAngles& a) {
  checkScene(s);
  cv::Mat img(s.height_px, s.width_px, CV_8UC3);
  for (int r = 0; r < img.rows; ++r) {  // a soft vertical gradient as the wall behind
    const auto v = static_cast<uchar>(200 - 60 * r / img.rows);
    img.row(r).setTo(cv::Scalar(v, v + 10 > 255 ? 255 : v + 10, v));
  }
  const double k = s.px_per_m;
  const Vec2 t = direction(s, s.trunk_lean_rad);
  const Vec2 u = direction(s, s.trunk_lean_rad + a.shoulder_rad);
  const Vec2 f = direction(s, s.trunk_lean_rad + a.shoulder_rad + a.elbow_rad);
  const Vec2 backward = direction(s, s.trunk_lean_rad - kPi / 2.0);
  const Vec2 shoulder = s.shoulder_px;
  const Vec2 hip = add(shoulder, t, k * s.trunk_m);
  const Vec2 elbow = add(shoulder, u, k * s.upper_arm_m);
  const Vec2 wrist = add(elbow, f, k * s.forearm_m);
  const cv::Scalar shirt(120, 80, 60), skin(140, 170, 210), sleeve(100, 70, 50);
  // Trunk: a thick band from shoulder to hip, 0.26 m deep, centred 0.06 m behind the joint.
  drawLimb(img, add(add(shoulder, backward, 0.06 * k), t, -0.05 * k), add(hip, backward, 0.06 * k),
           0.26 * k, shirt);
  cv::circle(img, cvp(add(add(shoulder, t, -0.22 * k), backward, 0.04 * k)),
             static_cast<int>(0.1 * k), skin, cv::FILLED, cv::LINE_AA);  // head
  const auto places = placeMarkers(s, a);
  const double marker_px = s.marker_m * k;
  drawMarker(img, s.setup.dictionary, s.setup.ids[0], places[0], marker_px);
  drawLimb(img, shoulder, elbow, 0.09 * k, sleeve);
  drawMarker(img, s.setup.dictionary, s.setup.ids[1], places[1], marker_px);
  drawLimb(img, elbow, wrist, 0.07 * k, skin);
  cv::circle(img, cvp(add(wrist, f, 0.05 * k)), static_cast<int>(0.045 * k), skin, cv::FILLED,
             cv::LINE_AA);  // hand
  drawMarker(img, s.setup.dictionary, s.setup.ids[2], places[2], marker_px);
  return img;
}

void writeSyntheticPhoto(const std::string& path, const SyntheticScene& scene,
                         const JointAngles& angles) {
  const cv::Mat img = renderSideView(scene, angles);
  bool ok = false;
  try {
    ok = cv::imwrite(path, img);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write image " + path + ": " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write image " + path);
}

DemoMotionRanges demoMotionRanges() {
  return {};
}

std::vector<JointAngles> makeDemoMotion(double fps, double max_rad, double task_rad) {
  const DemoMotionRanges r = demoMotionRanges();
  requireInRange("Video frame rate", "fps", fps, r.fps_lo, r.fps_hi, "1/s");
  requireInRange("Demo maximum angle", "max_deg", radToDeg(max_rad), r.max_lo_deg, r.max_hi_deg,
                 "deg");
  requireInRange("Demo task angle", "task_deg", radToDeg(task_rad), r.task_lo_deg,
                 radToDeg(max_rad) - r.task_margin_deg, "deg");
  const double rest = degToRad(10.0), sway = degToRad(1.5);
  const auto ease = [](double a, double b, double u) {  // cosine ease from a to b, u in [0, 1]
    return a + (b - a) * 0.5 * (1.0 - std::cos(kPi * u));
  };
  std::vector<JointAngles> frames;
  const auto n = static_cast<std::size_t>(std::floor(6.0 * fps)) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fps;
    double sh = 0.0;
    if (t < 1.5)
      sh = ease(rest, max_rad, t / 1.5);
    else if (t < 2.5)
      sh = ease(max_rad, task_rad, t - 1.5);
    else if (t < 4.5)
      sh = task_rad + sway * std::sin(2.0 * kPi * (t - 2.5));
    else
      sh = ease(task_rad, rest, std::min(1.0, (t - 4.5) / 1.5));
    frames.push_back({sh, degToRad(30.0 + 20.0 * std::sin(2.0 * kPi * t / 6.0))});
  }
  return frames;
}

void writeSyntheticVideo(const std::string& path, const SyntheticScene& scene,
                         const std::vector<JointAngles>& frames, double fps) {
  const DemoMotionRanges r = demoMotionRanges();
  requireInRange("Video frame rate", "fps", fps, r.fps_lo, r.fps_hi, "1/s");
  if (frames.empty()) throw InputError("frames", "a synthetic video needs at least one frame");
  checkScene(scene);
  cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps,
                         cv::Size(scene.width_px, scene.height_px));
  if (!writer.isOpened()) throw std::runtime_error("cannot write video " + path);
  for (const auto& a : frames) writer.write(renderSideView(scene, a));
  writer.release();
}

}  // namespace exo::imaging
