#pragma once
// Internal to core/imaging (and its tests): the OpenCV side. Nothing outside the area includes
// this header, so OpenCV stays a private dependency.

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "exo/imaging/frame_measurement.hpp"
#include "exo/imaging/synthetic_view.hpp"

namespace exo::imaging {

/// OpenCV's predefined dictionary for a name accepted by findMarkerDictionary.
cv::Ptr<cv::aruco::Dictionary> getCvDictionary(const std::string& name);

/// The detector settings used everywhere (sub-pixel corner refinement).
cv::Ptr<cv::aruco::DetectorParameters> makeDetectorParameters();

/// Every marker of `dictionary` in a BGR or grey image (default: makeDetectorParameters()).
std::vector<MarkerQuad> detectMarkerQuads(const cv::Mat& image, const std::string& dictionary,
                                          cv::Ptr<cv::aruco::DetectorParameters> params = {});

/// detectMarkerQuads + measureFromQuads.
FrameMeasurement measureImage(const cv::Mat& image, const MarkerSetup& setup, bool rectify);

/// The marker's code cells including its one-cell black border: (bits + 2)^2 values, 0 = black.
cv::Mat getMarkerCells(const std::string& dictionary, int id);

/// The synthetic side view of synthetic_view.hpp as a BGR image.
cv::Mat renderSideView(const SyntheticScene& scene, const JointAngles& angles);

}  // namespace exo::imaging
