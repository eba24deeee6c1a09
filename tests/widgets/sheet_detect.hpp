#pragma once
// The marker sheet's tests read their page images back with core/imaging's own ArUco detector;
// OpenCV stays in this one file, out of the Qt test.

#include <string>
#include <vector>

namespace exo::testing {

struct FoundMarker {
  int id = -1;
  double side_px = 0.0;  ///< mean of the four edges, sub-pixel corners
};

/// Every marker of `dictionary` in the grey image at `png_path`.
std::vector<FoundMarker> findSheetMarkers(const std::string& png_path,
                                          const std::string& dictionary);

}  // namespace exo::testing
