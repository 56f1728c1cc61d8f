// The scene the detector's samples are drawn in (pilsim dataset; the vision tests): the
// scenario's physical world with Robin at its start, a headless context and a renderer, and
// what Robin knows of each view, so that the detector is measured on the frames the loop gives
// it (robot_depth). See docs/vision.md.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "app/scenario.h"
#include "perception/gesture_view.h"
#include "perception/sensor_model.h"

namespace app {

// The scene the samples are drawn in: the scenario's physical world with Robin at its start,
// a headless context and a renderer. Sample i of (seed, split) is the same whenever drawn.
class GestureScene {
 public:
  explicit GestureScene(const Scenario& sc);
  ~GestureScene();
  struct Sample {
    perception::GestureUser user;
    perception::GestureView view;  // the frame as the sensor delivered it
    Eigen::Vector3d gaze_offset;
    Eigen::Vector3d velocity;      // the hand's, during the exposure (m/s)
    perception::SensorMotion motion;
    // what Robin knows of the view (perception/self_filter.h): its own bodies' depth as its
    // model draws them, with the leg it holds (0 where none is drawn), and the empty
    // workspace's expected depth (0 where unseen); both CV_32FC1, m
    cv::Mat known, workspace;
    // the share of the hand's pixels seen in the frame: the rest is hidden by what lies in
    // front of it (the leg Robin holds, its arm)
    double visible = 1.0;
  };
  // sample i: its user, scene and pose from the seed's streams "gesture_user/i",
  // "gesture_scene/i", "gesture_pose/i", the hand's motion from "gesture_motion/i" and the
  // sensor's draws from "sensor/i"; the empty workspace is seen once per seed through
  // `sensor`, from the stream "workspace"
  Sample sample(std::uint64_t seed, int i, perception::Split split,
                const perception::SensorSpec& sensor);
  // the share of the views in which Robin holds a leg across the line of sight (default
  // kHeldLegShare); the views that have it at a smaller share keep it at a larger one
  void set_held_leg_share(double share);
  const std::string& driver() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// the share of the views drawn with Robin holding a leg across the line of sight, as the
// in-range and shifted sets have it; training sets may draw more (pilsim dataset
// --held-leg-share)
inline constexpr double kHeldLegShare = 0.1;

// a view whose hand has at least this share of its pixels seen (not hidden by what lies in
// front of it) shows its gesture; one less seen may not (docs/vision.md, "Evaluation")
inline constexpr double kHandSeen = 0.5;

// the depth the detector is given, as Robin gives it in the loop (CameraPerception): `seen`
// (CV_32FC1, m, as the sensor delivered it) with what it knows blanked (its own bodies, the leg
// it holds, the empty workspace: perception::self_filter_mask with the loop's margin), and the
// occluders' depth the detector joins a hand across
struct RobotDepth {
  cv::Mat depth, occluders;
};
RobotDepth robot_depth(const cv::Mat& seen, const cv::Mat& known, const cv::Mat& workspace,
                       const perception::SensorSpec& sensor);

}  // namespace app
