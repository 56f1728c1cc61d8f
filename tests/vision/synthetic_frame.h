// What the synthetic frames of the detector's tests share (occluder_test.cpp,
// hand_parts_test.cpp): a camera whose frame is the world's, options without a table, and a
// mask's pixel count.
#pragma once

#include <opencv2/core.hpp>

#include "vision/gesture_detector.h"

namespace synthetic {

// 640x480, f = 500: a pixel's depth is its world z
inline vision::PinholeCamera camera() {
  vision::PinholeCamera cam;
  cam.fx = cam.fy = 500;
  cam.cx = 319.5;
  cam.cy = 239.5;
  return cam;
}

inline vision::DetectorOptions options() {
  vision::DetectorOptions o;
  o.table_height = -10;  // no table under the hand
  return o;
}

inline int count(const cv::Mat& m) { return cv::countNonZero(m); }

}  // namespace synthetic
