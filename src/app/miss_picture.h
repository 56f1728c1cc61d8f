// eval-detector --misses DIR: a picture of each frame the detector did not read right, as the
// detector received it, and of each pointing hand whose ray misses its target (docs/vision.md,
// "Looking at the misses").
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vision/gesture_detector.h"

namespace app {

// the frame the detector got beside the same frame with what it could not use shaded (no
// depth: blanked as Robin's or the empty workspace's, or missing), Robin's occluders
// outlined in cyan and each candidate's hand mask tinted (green, blue, red in rank order),
// under a caption; PNG bytes. bgr CV_8UC3, depth CV_32FC1 metres (0 = none), occluders
// CV_32FC1 or empty.
std::string miss_picture(const cv::Mat& bgr, const cv::Mat& depth, const cv::Mat& occluders,
                         const std::vector<vision::HandObservation>& candidates,
                         const std::string& caption);

// the same for a pointing hand read as pointing whose ray does not meet the table near its
// target: the ray drawn on both frames (magenta, from its origin to where it meets the table,
// or 0.5 m of it when it meets none) and the target ringed (yellow)
std::string aim_picture(const cv::Mat& bgr, const cv::Mat& depth, const cv::Mat& occluders,
                        const std::vector<vision::HandObservation>& candidates,
                        const vision::HandDetection& d, const vision::PinholeCamera& cam,
                        const Eigen::Vector3d& target, const std::string& caption);

}  // namespace app
