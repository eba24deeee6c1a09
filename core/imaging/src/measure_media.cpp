// Photos and videos: reading them through OpenCV, measuring each frame, and the video summary.
//
// A file is a photo when cv::imread decodes it, otherwise a video when cv::VideoCapture opens
// it and yields a frame. Frame i of a video is at time i / fps, fps being the file's own rate
// unless the caller gives one (the brief: frame time from the video's FPS; container time
// stamps are not used). Frames in which the trunk or upper-arm marker is missing are left out
// of the shoulder trace; findHeldWindow then judges the windows on the frames that remain.

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <filesystem>

#include "cv_imaging.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/imaging/measure_media.hpp"

namespace exo::imaging {
namespace {

void quietOpenCv() {
  static const bool done = [] {
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    return true;
  }();
  (void)done;
}

void requireFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError("file", "File (file) \"" + path + "\" does not exist");
  if (!fs::is_regular_file(path, ec))
    throw InputError("file", "File (file) \"" + path + "\" is not a regular file");
  if (fs::file_size(path, ec) == 0)
    throw InputError("file", "File (file) \"" + path + "\" is empty");
}

cv::Mat readImage(const std::string& path) {
  try {
    return cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    return {};
  }
}

bool openVideo(const std::string& path, cv::VideoCapture& cap) {
  try {
    if (cap.open(path, cv::CAP_FFMPEG) && cap.isOpened()) return true;
    return cap.open(path, cv::CAP_OPENCV_MJPEG) && cap.isOpened();
  } catch (const cv::Exception&) {
    return false;
  }
}

[[noreturn]] void notMedia(const std::string& path) {
  throw InputError("file", "File (file) \"" + path +
                               "\" is neither an image nor a video that can be read (expected "
                               "e.g. PNG, JPEG, or an AVI/MP4 video)");
}

}  // namespace

MediaKind probeMedia(const std::string& path) {
  quietOpenCv();
  requireFile(path);
  if (!readImage(path).empty()) return MediaKind::Photo;
  cv::VideoCapture cap;
  cv::Mat frame;
  if (openVideo(path, cap) && cap.read(frame) && !frame.empty()) return MediaKind::Video;
  notMedia(path);
}

PhotoSize readPhotoSize(const std::string& path) {
  quietOpenCv();
  requireFile(path);
  const cv::Mat img = readImage(path);
  if (img.empty()) {
    if (probeMedia(path) == MediaKind::Video)
      throw InputError("file", "File (file) \"" + path + "\" is a video; a photo is needed here");
    notMedia(path);
  }
  return {img.cols, img.rows};
}

PhotoMeasurement measurePhoto(const std::string& path, const MeasureOptions& options) {
  quietOpenCv();
  checkMarkerSetup(options.setup);
  requireFile(path);
  const cv::Mat img = readImage(path);
  if (img.empty()) notMedia(path);
  PhotoMeasurement m;
  m.width_px = img.cols;
  m.height_px = img.rows;
  m.frame = measureImage(img, options.setup, options.rectify);
  const bool none = m.frame.missing().size() == kMarkedSegmentCount && m.frame.other_ids.empty();
  if (none) {  // a hint when the markers are of another dictionary
    for (const auto& d : listMarkerDictionaries())
      if (findMarkerDictionary(options.setup.dictionary).name != d.name &&
          !detectMarkerQuads(img, d.name).empty())
        m.other_dictionaries.push_back(d.name);
  }
  return m;
}

VideoMeasurement measureVideo(const std::string& path, const MeasureOptions& options,
                              const Progress& progress) {
  quietOpenCv();
  checkMarkerSetup(options.setup);
  requireFile(path);
  cv::VideoCapture cap;
  if (!openVideo(path, cap)) notMedia(path);
  VideoMeasurement v;
  v.fps = options.fps > 0.0 ? options.fps : cap.get(cv::CAP_PROP_FPS);
  if (!(v.fps >= 0.1 && v.fps <= 1000.0))
    throw InputError("fps", "Video frame rate (fps) = " + formatNumber(v.fps) +
                                " 1/s read from \"" + path +
                                "\" is not usable: expected 0.1 to 1000; give the frame rate");
  cv::Mat frame;
  std::size_t index = 0;
  // The container's count may be missing or wrong: the fraction is capped below 1 until done.
  const double frames = std::max(1.0, cap.get(cv::CAP_PROP_FRAME_COUNT));
  progress.step(0.0);
  while (cap.read(frame) && !frame.empty()) {
    progress.step(std::min(0.99, static_cast<double>(index) / frames));
    v.width_px = frame.cols;
    v.height_px = frame.rows;
    const double t = static_cast<double>(index) / v.fps;
    const FrameMeasurement f = measureImage(frame, options.setup, options.rectify);
    for (const auto seg : f.missing()) ++v.frames_missing[static_cast<std::size_t>(seg)];
    v.time_s.push_back(t);
    v.shoulder_rad.push_back(f.shoulder_rad);
    v.elbow_rad.push_back(f.elbow_rad);
    if (f.shoulder_rad) {
      v.shoulder.time_s.push_back(t);
      v.shoulder.angle_rad.push_back(*f.shoulder_rad);
    }
    if (f.elbow_rad) {
      v.elbow.time_s.push_back(t);
      v.elbow.angle_rad.push_back(*f.elbow_rad);
    }
    ++index;
  }
  if (index == 0) notMedia(path);
  if (v.shoulder.angle_rad.empty()) {
    std::string what;
    for (int i = 0; i < 2; ++i) {
      const auto seg = static_cast<MarkedSegment>(i);
      what += (what.empty() ? "" : "; ") +
              describeMissingMarker(seg, options.setup,
                                    v.frames_missing[static_cast<std::size_t>(i)], index);
    }
    throw InputError("markers", "no frame of \"" + path +
                                    "\" shows both the trunk and the upper-arm marker, so shoulder "
                                    "flexion cannot be measured: " +
                                    what);
  }
  v.shoulder_max = calcTraceMaximum(v.shoulder);
  if (!v.elbow.angle_rad.empty()) v.elbow_max = calcTraceMaximum(v.elbow);
  v.held = findHeldPosture(v.shoulder);
  return v;
}

std::string describeMissingMarker(MarkedSegment segment, const MarkerSetup& setup,
                                  std::size_t frames_missing, std::size_t frames) {
  return toLabel(segment) + " marker (" + setup.dictionary + " id " +
         std::to_string(setup.idOf(segment)) + ") missing in " + std::to_string(frames_missing) +
         " of " + std::to_string(frames) + " frames";
}

std::string describeMissingMarkers(const VideoMeasurement& video, const MarkerSetup& setup) {
  std::string out;
  for (int i = 0; i < kMarkedSegmentCount; ++i)
    if (const std::size_t k = video.frames_missing[static_cast<std::size_t>(i)]; k > 0)
      out += (out.empty() ? "" : "; ") +
             describeMissingMarker(static_cast<MarkedSegment>(i), setup, k, video.time_s.size());
  return out;
}

}  // namespace exo::imaging
