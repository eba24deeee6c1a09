// ArUco detection through OpenCV's contrib module: the predefined dictionaries, the detector
// settings and the conversion of OpenCV's corner lists into MarkerQuad values.
//
// Corners are refined by fitting a line to each edge's contour points and intersecting the
// lines (CORNER_REFINE_CONTOUR): the direction we need is that of the edges, and a line fit
// uses every point along them. Measured on the tests' 42 px markers (D-IMAGING-6): worst
// angle error without refinement 2.0 deg, cornerSubPix 0.8 deg, contour fit 0.2 deg (clean).
// The image is converted to grey once; detection is OpenCV's adaptive-threshold search.

#include <opencv2/imgproc.hpp>

#include "cv_imaging.hpp"
#include "exo/imaging/marker_setup.hpp"

namespace exo::imaging {

static_assert(cv::aruco::DICT_4X4_50 == 0 && cv::aruco::DICT_ARUCO_ORIGINAL == 16 &&
                  cv::aruco::DICT_APRILTAG_36h11 == 20,
              "listMarkerDictionaries() mirrors OpenCV's PREDEFINED_DICTIONARY_NAME order");

cv::Ptr<cv::aruco::Dictionary> getCvDictionary(const std::string& name) {
  const DictionaryInfo& info = findMarkerDictionary(name);
  return cv::aruco::getPredefinedDictionary(info.cv_id);
}

cv::Ptr<cv::aruco::DetectorParameters> makeDetectorParameters() {
  auto p = cv::aruco::DetectorParameters::create();
  p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_CONTOUR;  // D-IMAGING-6
  return p;
}

std::vector<MarkerQuad> detectMarkerQuads(const cv::Mat& image, const std::string& dictionary,
                                          cv::Ptr<cv::aruco::DetectorParameters> params) {
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  else
    grey = image;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(grey, getCvDictionary(dictionary), corners, ids,
                           params ? params : makeDetectorParameters());
  std::vector<MarkerQuad> quads;
  for (std::size_t i = 0; i < ids.size() && i < corners.size(); ++i) {
    if (corners[i].size() != 4) continue;
    MarkerQuad q;
    q.id = ids[i];
    for (std::size_t k = 0; k < 4; ++k) q.corners[k] = {corners[i][k].x, corners[i][k].y};
    quads.push_back(q);
  }
  return quads;
}

FrameMeasurement measureImage(const cv::Mat& image, const MarkerSetup& setup, bool rectify) {
  return measureFromQuads(detectMarkerQuads(image, setup.dictionary), setup, rectify);
}

cv::Mat getMarkerCells(const std::string& dictionary, int id) {
  const auto dict = getCvDictionary(dictionary);
  cv::Mat cells;
  cv::aruco::drawMarker(dict, id, dict->markerSize + 2, cells, 1);  // one pixel per cell
  return cells;
}

}  // namespace exo::imaging
