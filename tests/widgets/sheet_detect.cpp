#include "sheet_detect.hpp"

#include <opencv2/imgcodecs.hpp>

#include "cv_imaging.hpp"

namespace exo::testing {

std::vector<FoundMarker> findSheetMarkers(const std::string& png_path,
                                          const std::string& dictionary) {
  const cv::Mat img = cv::imread(png_path, cv::IMREAD_GRAYSCALE);
  std::vector<FoundMarker> found;
  if (img.empty()) return found;
  for (const auto& q : imaging::detectMarkerQuads(img, dictionary))
    found.push_back({q.id, imaging::calcMarkerSide(q)});
  return found;
}

}  // namespace exo::testing
