// What Robin blanks from a depth image it took before it looks for a hand (issue 15): what it
// knows is there, and nothing the simulator knows. Shared by the loop (CameraPerception) and
// the detector's datasets (pilsim dataset, eval-detector), so that both measure the detector on
// the frames the robot gives it.
#pragma once

#include <opencv2/core.hpp>

#include "perception/sensor_spec.h"

namespace perception {

// bodies: the depth (m, CV_32FC1) of Robin's own bodies as its model draws them at its joint
// angles (and the leg it holds), 0 where none is drawn; workspace: the empty workspace's
// expected depth (WorkspaceModel::expected_depth), 0 where it was not seen. A pixel is blanked
// where the seen depth is one of its bodies' (not nearer than the model's by more than 2 cm: a
// hand held in front of its arm stays), grown by a pixel round their outlines, or where it is at
// or beyond the empty workspace's, within margin_m plus three times the sensor's axial noise.
// Returns the mask (CV_8UC1, 255 where blanked); occluders := the bodies' model depth where
// they are seen (before the growth), 0 elsewhere: what the detector joins a hand across.
cv::Mat self_filter_mask(const cv::Mat& seen, const cv::Mat& bodies, const cv::Mat& workspace,
                         double margin_m, const SensorSpec& sensor, cv::Mat& occluders);

}  // namespace perception
