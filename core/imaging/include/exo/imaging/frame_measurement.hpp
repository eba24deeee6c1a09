#pragma once
// One frame's measurement from the marker quadrilaterals found in it (no image library here:
// detection is in measure_media.hpp). A marker's distal axis is its printed top-to-bottom
// direction (D-IMAGING-1); the camera's tilt against the sagittal plane is removed using the
// markers' own square shape (D-IMAGING-3).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "exo/imaging/joint_angles.hpp"
#include "exo/imaging/marker_setup.hpp"

namespace exo::imaging {

/// A detected marker: its id and its corners (pixels) in ArUco order: the printed marker's
/// top-left, top-right, bottom-right, bottom-left.
struct MarkerQuad {
  int id = -1;
  std::array<Vec2, 4> corners{};
};

/// 2x2 linear map of image directions (row-major a b / c d).
struct Mat2 {
  double a = 1.0, b = 0.0, c = 0.0, d = 1.0;
  Vec2 apply(Vec2 v) const { return {a * v.x + b * v.y, c * v.x + d * v.y}; }
};

/// The marker's distal axis (unit vector, image pixels) after `rectify`: the mean of its
/// top-to-bottom direction and its left-to-right direction turned a quarter turn.
Vec2 calcMarkerAxis(const MarkerQuad& quad, const Mat2& rectify = {});

/// The map that turns the markers' parallelograms back into squares: N^(-1/2), N the mean of
/// M M^T / |det M| over the markers (M: a marker's edge vectors). Identity for no usable marker.
Mat2 calcRectification(const std::vector<MarkerQuad>& quads);

/// A projective map of the image plane that sends the line 1 + l . (p - centre) / scale = 0
/// (the plane's vanishing line) to infinity: p -> centre + (p - centre) / (1 + l . (p - centre) /
/// scale).
struct VanishingLineMap {
  Vec2 centre{0.0, 0.0};  ///< px
  double scale = 1000.0;  ///< px
  Vec2 l{0.0, 0.0};       ///< dimensionless; 0 = identity
  Vec2 apply(Vec2 p) const;
};

/// The vanishing line that makes the markers' shapes agree: after the map every marker should
/// be a parallelogram and all should share one affine distortion (markers on parallel planes,
/// D-IMAGING-3). Levenberg-Marquardt over l from 0, lightly regularised toward 0 so that a
/// direction the markers cannot see (all of them on one line) stays uncorrected. Identity for
/// fewer than two usable markers.
VanishingLineMap calcVanishingLineMap(const std::vector<MarkerQuad>& quads);

/// Side length of a marker (pixels): mean of its four edges.
double calcMarkerSide(const MarkerQuad& quad);

struct FrameMeasurement {
  std::array<std::optional<MarkerQuad>, kMarkedSegmentCount> markers;  ///< per MarkedSegment
  std::vector<int> other_ids;          ///< detected ids of the dictionary used by no segment
  std::optional<double> shoulder_rad;  ///< needs the trunk and upper-arm markers
  std::optional<double> elbow_rad;     ///< needs the upper-arm and forearm markers
  /// Segments whose marker was not found, in MarkedSegment order.
  std::vector<MarkedSegment> missing() const;
  bool complete() const { return shoulder_rad && elbow_rad; }
};

/// Picks each segment's marker among `detected` (the largest when an id appears twice) and
/// measures what it can. `rectify` = true first removes the camera tilt (calcVanishingLineMap,
/// then calcRectification); false uses the image directions as they are.
FrameMeasurement measureFromQuads(const std::vector<MarkerQuad>& detected, const MarkerSetup& setup,
                                  bool rectify = true);

/// A sentence naming what is missing, e.g. "forearm marker (DICT_4X4_50 id 2) not found;
/// found: trunk (id 0), upper arm (id 1)". Empty when nothing is missing.
std::string describeMissing(const FrameMeasurement& frame, const MarkerSetup& setup);

}  // namespace exo::imaging
