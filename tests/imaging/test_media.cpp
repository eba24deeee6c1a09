// Photos and videos through the files: a video of a known motion gives its known maximum and
// task angle; unreadable files, missing markers and other dictionaries give clear errors.

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "cv_imaging.hpp"
#include "degrade.hpp"
#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/imaging/measure_media.hpp"
#include "exo/imaging/synthetic_view.hpp"
#include "exo/testing/scratch_dir.hpp"

using namespace exo;
using namespace exo::imaging;

namespace {
std::string tempDir(const std::string& name) {
  return exo::testing::scratchDir("imaging_" + name);
}
SyntheticScene smallScene() {
  return makeSmallScene();
}
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field() + ": " + e.what();
  }
  return "no InputError";
}
}  // namespace

TEST(Media, VideoOfAKnownMotionGivesItsMaximumAndTaskAngle) {
  const std::string dir = tempDir("video");
  const std::string path = dir + "/motion.avi";
  const double fps = 25.0, max_deg = 150.0, task_deg = 100.0;
  const auto motion = makeDemoMotion(fps, degToRad(max_deg), degToRad(task_deg));
  writeSyntheticVideo(path, smallScene(), motion, fps);
  // The truth through the same rule.
  std::vector<double> t, sh;
  for (std::size_t i = 0; i < motion.size(); ++i) {
    t.push_back(static_cast<double>(i) / fps);
    sh.push_back(motion[i].shoulder_rad);
  }
  const auto truth = findHeldWindow(t, sh);
  ASSERT_TRUE(truth.has_value());
  EXPECT_DOUBLE_EQ(truth->start_s, 3.0);
  EXPECT_NEAR(radToDeg(truth->mean_rad), task_deg, 1e-9);

  EXPECT_EQ(probeMedia(path), MediaKind::Video);
  const VideoMeasurement v = measureVideo(path, {});
  EXPECT_DOUBLE_EQ(v.fps, fps);
  ASSERT_EQ(v.time_s.size(), motion.size());
  EXPECT_DOUBLE_EQ(v.time_s[50], 2.0);
  EXPECT_EQ(v.shoulder.time_s.size(), motion.size());  // every frame measured
  double worst = 0.0;
  for (std::size_t i = 0; i < motion.size(); ++i) {
    ASSERT_TRUE(v.shoulder_rad[i] && v.elbow_rad[i]) << i;
    worst = std::max({worst, std::abs(*v.shoulder_rad[i] - motion[i].shoulder_rad),
                      std::abs(*v.elbow_rad[i] - motion[i].elbow_rad)});
  }
  std::printf(
      "[accuracy] video MJPG 800x600: worst frame error %.2f deg, ROM %.2f deg (true %.0f), "
      "task %.2f deg (true %.0f)\n",
      radToDeg(worst), radToDeg(v.shoulder_max.angle_rad), max_deg,
      v.held ? radToDeg(v.held->mean_rad) : -1.0, task_deg);
  EXPECT_LT(radToDeg(worst), 1.5);  // MJPG-compressed 5 px cells: clean-ish, 1.5 deg
  EXPECT_NEAR(radToDeg(v.shoulder_max.angle_rad), max_deg, 1.0);
  EXPECT_NEAR(v.shoulder_max.time_s, 1.5, 0.1);  // the peak is at 1.5 s
  ASSERT_TRUE(v.elbow_max.has_value());
  EXPECT_NEAR(radToDeg(v.elbow_max->angle_rad), 50.0, 1.0);
  ASSERT_TRUE(v.held.has_value());
  EXPECT_EQ(v.held->first, truth->first);  // the same window as the truth
  EXPECT_EQ(v.held->last, truth->last);
  EXPECT_NEAR(radToDeg(v.held->mean_rad), task_deg, 0.5);  // mean of 25 frames: 0.5 deg
  std::filesystem::remove_all(dir);
}

TEST(Media, AVideoReportsItsProgressAndStopsWhenCancelled) {
  const std::string path = tempDir("cancel") + "/motion.avi";
  const double fps = 25.0;
  const auto motion = makeDemoMotion(fps, degToRad(150.0), degToRad(100.0));
  writeSyntheticVideo(path, smallScene(), motion, fps);
  std::atomic<double> fraction{-1.0};
  std::atomic<bool> cancel{false};
  // In full: the fraction reaches the last frame's index / frame count, capped at 0.99 (the
  // container's count may be wrong, so "done" is the result, not the bar).
  measureVideo(path, {}, Progress(&fraction, &cancel));
  const double n = static_cast<double>(motion.size());
  EXPECT_NEAR(fraction.load(), std::min(0.99, (n - 1.0) / n), 1e-12);
  // Asked to stop before it starts: it throws Cancelled and measures nothing.
  cancel = true;
  fraction = -1.0;
  EXPECT_THROW(measureVideo(path, {}, Progress(&fraction, &cancel)), Cancelled);
  EXPECT_EQ(fraction.load(), 0.0);  // the first step, before any frame
  // Without a Progress nothing can stop it (the CLI).
  EXPECT_EQ(measureVideo(path, {}).time_s.size(), motion.size());
}

TEST(Media, PhotoThroughAFileAndItsFps) {
  const std::string dir = tempDir("photo");
  writeSyntheticPhoto(dir + "/p.png", smallScene(), {degToRad(110.0), degToRad(45.0)});
  EXPECT_EQ(probeMedia(dir + "/p.png"), MediaKind::Photo);
  const PhotoMeasurement p = measurePhoto(dir + "/p.png", {});
  EXPECT_EQ(p.width_px, 800);
  ASSERT_TRUE(p.frame.complete());
  EXPECT_NEAR(radToDeg(*p.frame.shoulder_rad), 110.0, 1.0);
  EXPECT_NEAR(radToDeg(*p.frame.elbow_rad), 45.0, 1.0);
  std::filesystem::remove_all(dir);
}

TEST(Media, UnreadableFilesAreInputErrors) {
  const std::string dir = tempDir("bad");
  EXPECT_NE(errorOf([&] { probeMedia(dir + "/nothing.png"); }).find("does not exist"),
            std::string::npos);
  writeFileAtomic(dir + "/empty.png", "");
  EXPECT_NE(errorOf([&] { measurePhoto(dir + "/empty.png", {}); }).find("is empty"),
            std::string::npos);
  writeFileAtomic(dir + "/junk.avi", std::string(5000, 'x') + "not a video");
  const std::string e = errorOf([&] { measureVideo(dir + "/junk.avi", {}); });
  EXPECT_EQ(e.rfind("file: ", 0), 0u) << e;
  EXPECT_NE(errorOf([&] { probeMedia(dir + "/junk.avi"); }).find("neither an image nor a video"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { probeMedia(dir); }).find("not a regular file"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Media, MissingMarkersAreNamed) {
  const std::string dir = tempDir("missing");
  SyntheticScene s = smallScene();
  const JointAngles a{degToRad(60.0), degToRad(30.0)};
  // No marker at all: a blank picture.
  cv::imwrite(dir + "/blank.png", cv::Mat(600, 800, CV_8UC3, cv::Scalar(180, 180, 180)));
  const PhotoMeasurement blank = measurePhoto(dir + "/blank.png", {});
  EXPECT_FALSE(blank.frame.shoulder_rad || blank.frame.elbow_rad);
  EXPECT_EQ(blank.frame.missing().size(), 3u);
  EXPECT_TRUE(blank.other_dictionaries.empty());
  // One marker missing: the forearm marker's corner is covered.
  cv::Mat img = renderSideView(s, a);
  const auto c = calcSyntheticMarkerCorners(s, a);
  img = test::occlude(
      img, cv::Rect(static_cast<int>(c[2][2].x) - 6, static_cast<int>(c[2][2].y) - 6, 12, 12), 90);
  cv::imwrite(dir + "/one.png", img);
  const PhotoMeasurement one = measurePhoto(dir + "/one.png", {});
  ASSERT_TRUE(one.frame.shoulder_rad.has_value());
  EXPECT_NEAR(radToDeg(*one.frame.shoulder_rad), 60.0, 1.0);
  EXPECT_FALSE(one.frame.elbow_rad.has_value());
  EXPECT_NE(describeMissing(one.frame, s.setup).find("forearm marker (DICT_4X4_50 id 2) not found"),
            std::string::npos);
  // Markers of another dictionary: the hint names it.
  SyntheticScene other = s;
  other.setup.dictionary = "DICT_6X6_250";
  writeSyntheticPhoto(dir + "/other.png", other, a);
  const PhotoMeasurement o = measurePhoto(dir + "/other.png", {});
  EXPECT_FALSE(o.frame.shoulder_rad.has_value());
  EXPECT_NE(std::find(o.other_dictionaries.begin(), o.other_dictionaries.end(), "DICT_6X6_250"),
            o.other_dictionaries.end());
  // A video without markers: InputError naming the markers.
  writeSyntheticVideo(dir + "/v.avi", other, {a, a, a}, 10.0);
  const std::string e = errorOf([&] { measureVideo(dir + "/v.avi", {}); });
  EXPECT_NE(e.find("markers: no frame"), std::string::npos) << e;
  EXPECT_NE(e.find("trunk marker (DICT_4X4_50 id 0) missing in 3 of 3 frames"), std::string::npos)
      << e;
  std::filesystem::remove_all(dir);
}

TEST(Media, PhotoSizeIsForPhotosOnly) {
  const std::string dir = tempDir("size");
  writeSyntheticPhoto(dir + "/p.jpg", smallScene(), {0.5, 0.5});
  const PhotoSize s = readPhotoSize(dir + "/p.jpg");
  EXPECT_EQ(s.width_px, 800);
  EXPECT_EQ(s.height_px, 600);
  writeSyntheticVideo(dir + "/v.avi", smallScene(), {{0.5, 0.5}}, 10.0);
  EXPECT_NE(errorOf([&] { readPhotoSize(dir + "/v.avi"); }).find("is a video"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// D-ONE-15: the missing-marker words both front ends show, from core.
TEST(Media, MissingMarkersInWords) {
  const MarkerSetup setup;
  EXPECT_EQ(describeMissingMarker(MarkedSegment::Trunk, setup, 3, 10),
            "trunk marker (DICT_4X4_50 id 0) missing in 3 of 10 frames");
  VideoMeasurement v;
  v.time_s = {0.0, 0.1, 0.2, 0.3};
  EXPECT_EQ(describeMissingMarkers(v, setup), "");
  v.frames_missing = {0, 2, 4};
  EXPECT_EQ(describeMissingMarkers(v, setup),
            toLabel(static_cast<MarkedSegment>(1)) + " marker (DICT_4X4_50 id " +
                std::to_string(setup.ids[1]) + ") missing in 2 of 4 frames; " +
                toLabel(static_cast<MarkedSegment>(2)) + " marker (DICT_4X4_50 id " +
                std::to_string(setup.ids[2]) + ") missing in 4 of 4 frames");
}
