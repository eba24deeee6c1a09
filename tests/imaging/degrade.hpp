#pragma once
// Image degradations for the imaging tests: what a real camera adds to the synthetic view.
// Every random choice takes an explicit seed.

#include <opencv2/core.hpp>

#include "exo/imaging/joint_angles.hpp"

namespace exo::imaging::test {

/// Additive Gaussian noise of `sigma` grey levels (seeded).
cv::Mat addNoise(const cv::Mat& img, double sigma, unsigned seed);
/// Gaussian blur of `sigma` px (defocus, motion smear).
cv::Mat blur(const cv::Mat& img, double sigma_px);
/// The homography of a camera turned by `yaw_rad` about the vertical and `pitch_rad` about
/// the horizontal image axis, focal length `focal_px`, centred on the image: what a camera
/// that is not square to the sagittal plane sees.
cv::Matx33d cameraTilt(const cv::Size& size, double yaw_rad, double pitch_rad, double focal_px);
cv::Mat warp(const cv::Mat& img, const cv::Matx33d& h);
/// A filled grey box (an object in front of the wearer) over [x0, x1] x [y0, y1] px.
cv::Mat occlude(const cv::Mat& img, cv::Rect box, int grey);
/// JPEG round trip at `quality` (0-100).
cv::Mat jpeg(const cv::Mat& img, int quality);

}  // namespace exo::imaging::test
