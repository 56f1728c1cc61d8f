// What Robin knows of its workspace, and nothing more (issue 15): depth images of the empty
// workspace that its head camera took before the user stepped in (kept as world points, so
// they can be compared with a view from any head pose), and its own body through its URDF
// model at the joint angles its encoders read. A leg it holds is where its grip put it: the
// leg's pose relative to the gripping link is noted once at the first look after the grasp.
// Objects that moved since the empty workspace was seen (a leg taken from the rack, a table
// top put down) are the detector's problem, as on the real robot.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "perception/sensor_model.h"
#include "pil/rng.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "sim/sim_world.h"

namespace perception {

// where the robot looks to see the empty workspace before the user steps in: where gestures
// are shown, where legs are handed over and the table top
std::vector<Eigen::Vector3d> workspace_looks(const sim::SceneSpec& scene);

class WorkspaceModel {
 public:
  // the robot looks at each of `looks` (world points; its head turned there by its model, the
  // world itself untouched) and takes one depth image through the sensor of the workspace
  // without the user and without its own body (it filters itself out by its model anyway)
  void capture(const sim::SimWorld& world, render::Renderer& renderer,
               const render::Intrinsics& K, const std::vector<Eigen::Vector3d>& looks,
               const SensorSpec& sensor, pil::Rng& rng);
  bool captured() const { return !points_.empty(); }
  std::size_t points() const { return points_.size(); }

  // the empty workspace's depth at each pixel of `camera` (CV_32FC1, 0 where it was not seen):
  // the captured points projected, the nearest kept, each splatted over 3x3 pixels
  cv::Mat expected_depth(const render::Camera& camera) const;

  // Robin's own links at the encoders' joint angles (URDF geometry), and the leg it holds
  // (`held` >= 0) where its grip put it
  std::vector<render::Body> robot_bodies(const sim::SimWorld& world, int held);

 private:
  std::vector<Eigen::Vector3f> points_;  // world points of the empty workspace
  int grip_leg_ = -1;                    // the leg whose grip was noted
  int grip_link_ = -1;                   // the link holding it
  Eigen::Isometry3d X_LB = Eigen::Isometry3d::Identity();  // its mesh frame in that link
};

}  // namespace perception
