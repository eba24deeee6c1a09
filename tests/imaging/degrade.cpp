#include "degrade.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace exo::imaging::test {

cv::Mat addNoise(const cv::Mat& img, double sigma, unsigned seed) {
  cv::RNG rng(seed);
  cv::Mat noise(img.size(), CV_32FC(img.channels()));
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  cv::Mat f;
  img.convertTo(f, CV_32F);
  f += noise;
  cv::Mat out;
  f.convertTo(out, img.type());
  return out;
}

cv::Mat blur(const cv::Mat& img, double sigma_px) {
  cv::Mat out;
  cv::GaussianBlur(img, out, {0, 0}, sigma_px);
  return out;
}

cv::Matx33d cameraTilt(const cv::Size& size, double yaw_rad, double pitch_rad, double focal_px) {
  const double cx = (size.width - 1) / 2.0, cy = (size.height - 1) / 2.0;
  const cv::Matx33d K{focal_px, 0, cx, 0, focal_px, cy, 0, 0, 1};
  const double cy_ = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  const cv::Matx33d Ry{cy_, 0, sy, 0, 1, 0, -sy, 0, cy_};
  const cv::Matx33d Rx{1, 0, 0, 0, cp, -sp, 0, sp, cp};
  cv::Matx33d h = K * Rx * Ry * K.inv();
  // Re-centre: the camera is turned about the wearer, who stays in the middle of the picture.
  const cv::Vec3d c = h * cv::Vec3d(cx, cy, 1.0);
  const cv::Matx33d t{1, 0, cx - c[0] / c[2], 0, 1, cy - c[1] / c[2], 0, 0, 1};
  return t * h;
}

cv::Mat warp(const cv::Mat& img, const cv::Matx33d& h) {
  cv::Mat out;
  cv::warpPerspective(img, out, h, img.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

cv::Mat occlude(const cv::Mat& img, cv::Rect box, int grey) {
  cv::Mat out = img.clone();
  cv::rectangle(out, box, cv::Scalar(grey, grey, grey), cv::FILLED);
  return out;
}

cv::Mat jpeg(const cv::Mat& img, int quality) {
  std::vector<uchar> buf;
  cv::imencode(".jpg", img, buf, {cv::IMWRITE_JPEG_QUALITY, quality});
  return cv::imdecode(buf, cv::IMREAD_COLOR);
}

}  // namespace exo::imaging::test
