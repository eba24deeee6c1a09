#pragma once
// A synthetic side view of a wearer with the three markers in place, rendered at known joint
// angles: a demo input for the measurement (exostudio-cli markers --demo-photo/--demo-video),
// and the ground truth of the tests. The body is drawn as simple shapes in the sagittal plane
// seen square-on (orthographic, px_per_m pixels per metre); each marker, with a one-cell white
// margin, is stuck on its segment as D-IMAGING-1 says and anti-aliased by 4x supersampling.

#include <array>
#include <string>
#include <vector>

#include "exo/imaging/joint_angles.hpp"
#include "exo/imaging/marker_setup.hpp"

namespace exo::imaging {

struct SyntheticScene {
  int width_px = 1280;
  int height_px = 960;
  double px_per_m = 800.0;         ///< image scale in the sagittal plane (px/m)
  Vec2 shoulder_px{640.0, 400.0};  ///< shoulder joint centre in the image (px)
  double trunk_lean_rad = 0.0;     ///< trunk axis turned forward from vertical (rad)
  double trunk_m = 0.50;           ///< shoulder to hip (m)
  double upper_arm_m = 0.30;       ///< shoulder to elbow (m)
  double forearm_m = 0.26;         ///< elbow to wrist (m)
  double marker_m = 0.06;          ///< marker side, black square edge (m)
  MarkerSetup setup;               ///< dictionary, ids and facing
};

/// A small scene for quick runs (tests, videos): 800 x 600 px, 8 cm markers at 500 px/m, so
/// 40 px markers (6.7 px per cell of a 4x4 marker), the shoulder at (400, 270) px.
SyntheticScene makeSmallScene();

/// Where each marker's corners land (px, ArUco order), in MarkedSegment order: the truth.
std::array<std::array<Vec2, 4>, kMarkedSegmentCount> calcSyntheticMarkerCorners(
    const SyntheticScene& scene, const JointAngles& angles);

/// Writes the view as an image; the format follows the extension (.png, .jpg, .bmp).
/// InputError for a bad scene, std::runtime_error when the file cannot be written.
void writeSyntheticPhoto(const std::string& path, const SyntheticScene& scene,
                         const JointAngles& angles);

/// The demo motion of a synthetic video, sampled at `fps` (6 s long): the arm rises from 10 deg
/// to `max_rad` in 1.5 s, comes down to `task_rad` by 2.5 s, holds it with a 1 Hz sway of
/// +-1.5 deg until 4.5 s, then goes back down to 10 deg at 6 s; the elbow bends 30 + 20
/// sin(2 pi t / 6 s) deg. So the true ROM is max_rad (reached at 1.5 s) and the first held
/// 1 s window is [3 s, 4 s) with mean task_rad. InputError unless 30 <= max <= 180 deg and
/// 20 deg <= task <= max - 25 deg (so that no earlier window looks held).
std::vector<JointAngles> makeDemoMotion(double fps, double max_rad, double task_rad);

/// The ranges makeDemoMotion and writeSyntheticVideo accept (the CLI's flags state them too).
struct DemoMotionRanges {
  double fps_lo = 1.0, fps_hi = 240.0;           ///< frame rate (1/s)
  double max_lo_deg = 30.0, max_hi_deg = 180.0;  ///< highest flexion (deg)
  double task_lo_deg = 20.0;                     ///< held flexion, at least (deg)
  double task_margin_deg = 25.0;                 ///< held flexion, at most max - this (deg)
};
DemoMotionRanges demoMotionRanges();

/// Writes one frame per entry as an MJPG AVI at `fps` frames per second.
void writeSyntheticVideo(const std::string& path, const SyntheticScene& scene,
                         const std::vector<JointAngles>& frames, double fps);

}  // namespace exo::imaging
