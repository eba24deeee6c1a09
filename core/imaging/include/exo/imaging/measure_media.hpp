#pragma once
// Measuring shoulder and elbow flexion in a side-view photo or video of a wearer with ArUco
// markers on trunk, upper arm and forearm. A photo gives one frame; a video gives the angle
// trace over time (frame time = frame index / FPS), its maximum (the range of motion) and the
// held task angle by the device's 1 s window rule (SPEC 4.3).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "exo/common/csv.hpp"
#include "exo/common/progress.hpp"
#include "exo/imaging/frame_measurement.hpp"
#include "exo/imaging/marker_setup.hpp"
#include "exo/imaging/trajectory.hpp"

namespace exo::imaging {

struct MeasureOptions {
  MarkerSetup setup;
  bool rectify = true;  ///< undo the camera's tilt from the markers' shape (D-IMAGING-3)
  double fps = 0.0;     ///< frames per second; 0 = the video file's own
};

enum class MediaKind { Photo, Video };

/// Whether `path` is a still image or a video OpenCV can read. InputError (field "file") when
/// the file is missing, empty or neither.
MediaKind probeMedia(const std::string& path);

struct PhotoSize {
  int width_px = 0;
  int height_px = 0;
};

/// The size of a photo (for the manual fallback's point check). InputError (field "file")
/// when `path` is not a readable still image.
PhotoSize readPhotoSize(const std::string& path);

struct PhotoMeasurement {
  int width_px = 0;
  int height_px = 0;
  FrameMeasurement frame;
  /// When no marker of the setup's dictionary was found: the other predefined dictionaries
  /// whose markers are in the picture (a hint that --dict is wrong). Empty otherwise.
  std::vector<std::string> other_dictionaries;
};

/// Detects the markers in a photo and measures what it can (see FrameMeasurement: an angle is
/// empty when one of its markers is missing). InputError for an unreadable file or a bad setup.
PhotoMeasurement measurePhoto(const std::string& path, const MeasureOptions& options);

struct VideoMeasurement {
  double fps = 0.0;  ///< frames per second used for the frame times
  int width_px = 0;
  int height_px = 0;
  std::vector<double> time_s;                       ///< per frame read: index / fps (s)
  std::vector<std::optional<double>> shoulder_rad;  ///< per frame; empty = not measured
  std::vector<std::optional<double>> elbow_rad;     ///< per frame; empty = not measured
  std::array<std::size_t, kMarkedSegmentCount> frames_missing{};  ///< frames without that marker
  AngleTrace shoulder;                                            ///< the measured shoulder samples
  AngleTrace elbow;                                               ///< the measured elbow samples
  TraceMaximum shoulder_max;              ///< range of motion: maximum shoulder flexion
  std::optional<TraceMaximum> elbow_max;  ///< empty when the elbow was never measured
  std::optional<HeldWindow> held;  ///< first held 1 s window of the shoulder trace: task angle
};

/// Measures every frame of a video. InputError (field "file") when unreadable or without
/// frames, (field "fps") when the file has no usable frame rate and options.fps is 0, and
/// (field "markers") naming what is missing when no frame shows the trunk and upper-arm
/// markers together. `progress` is stepped before each frame (the fraction of the file's frame
/// count): a cancel throws exo::Cancelled within one frame's work.
VideoMeasurement measureVideo(const std::string& path, const MeasureOptions& options,
                              const Progress& progress = {});

/// A video's angles as `exostudio-cli measure VIDEO --csv` writes them and the Measure view
/// exports them: the frames with the shoulder measured, time_s, shoulder_deg, and elbow_deg
/// only when every such frame has the elbow too.
CsvTable makeVideoAngleTable(const VideoMeasurement& video);

/// One marker's absence in words: "trunk marker (DICT_4X4_50 id 0) missing in 3 of 10 frames".
std::string describeMissingMarker(MarkedSegment segment, const MarkerSetup& setup,
                                  std::size_t frames_missing, std::size_t frames);

/// describeMissingMarker for every marker missing in some of the video's frames, joined by
/// "; ": the warning both front ends show. Empty when every frame shows every marker.
std::string describeMissingMarkers(const VideoMeasurement& video, const MarkerSetup& setup);

}  // namespace exo::imaging
