#include "perception/workspace_model.h"

#include <limits>
#include <set>
#include <string>

#include "perception/gesture_view.h"
#include "perception/scene_view.h"
#include "robot/gaze.h"

namespace perception {

std::vector<Eigen::Vector3d> workspace_looks(const sim::SceneSpec& sc) {
  std::vector<Eigen::Vector3d> looks{gesture_gaze_point(sc), sc.user_palm_handover};
  if (!sc.locations.empty()) looks.push_back(sc.location(0));
  return looks;
}

void WorkspaceModel::capture(const sim::SimWorld& world, render::Renderer& renderer,
                             const render::Intrinsics& K, const std::vector<Eigen::Vector3d>& looks,
                             const SensorSpec& sensor, pil::Rng& rng) {
  const robot::RobotModel& model = world.model();
  std::set<std::string> robot;
  for (int l = 0; l < model.num_links(); ++l) robot.insert(model.link_name(l));
  std::vector<render::Body> empty;
  for (render::Body& b : to_bodies(world.snapshot()))
    if (!robot.count(b.name) && b.name.rfind("user", 0) != 0) empty.push_back(std::move(b));
  const robot::HeadGaze head(model);
  const int eye = model.link("left_eye_camera");
  points_.clear();
  for (const Eigen::Vector3d& p : looks) {
    render::Camera cam;
    cam.K = K;
    cam.X_WC = model.link_poses(head.look_at(world.targets(), p).q)[eye];
    render::Frame f = renderer.render(empty, cam);
    apply_sensor(f, sensor, SensorMotion{}, rng);
    for (int v = 0; v < f.depth.rows; v += 2) {
      const float* z = f.depth.ptr<float>(v);
      for (int u = 0; u < f.depth.cols; u += 2)
        if (z[u] > 0) points_.push_back(cam.unproject(u, v, z[u]).cast<float>());
    }
  }
}

cv::Mat WorkspaceModel::expected_depth(const render::Camera& camera) const {
  const render::Intrinsics& K = camera.K;
  cv::Mat z(K.height, K.width, CV_32FC1, cv::Scalar(0.0f));
  const Eigen::Isometry3f X_CW = camera.X_WC.inverse().cast<float>();
  const float fx = static_cast<float>(K.fx), fy = static_cast<float>(K.fy),
              cx = static_cast<float>(K.cx), cy = static_cast<float>(K.cy);
  for (const Eigen::Vector3f& p_W : points_) {
    const Eigen::Vector3f p = X_CW * p_W;
    if (p.z() <= 0.05f) continue;
    const int u = static_cast<int>(std::lround(fx * p.x() / p.z() + cx));
    const int v = static_cast<int>(std::lround(fy * p.y() / p.z() + cy));
    for (int dv = -1; dv <= 1; ++dv)
      for (int du = -1; du <= 1; ++du) {
        const int uu = u + du, vv = v + dv;
        if (uu < 0 || vv < 0 || uu >= K.width || vv >= K.height) continue;
        float& d = z.at<float>(vv, uu);
        if (d == 0.0f || p.z() < d) d = p.z();
      }
  }
  return z;
}

std::vector<render::Body> WorkspaceModel::robot_bodies(const sim::SimWorld& world, int held) {
  const robot::RobotModel& model = world.model();
  // the encoders' angles through the URDF: where Robin believes its links are
  const std::vector<Eigen::Isometry3d> X_WL = model.link_poses(world.joint_positions());
  std::vector<render::Body> out;
  for (int l = 0; l < model.num_links(); ++l) {
    const robot::LinkGeometry& g = model.geometry(l);
    if (g.mesh.empty()) continue;
    render::Body b;
    b.name = model.link_name(l);
    b.mesh = g.mesh;
    b.X_WB = X_WL[l] * g.X_LG;
    b.scale = g.scale;
    out.push_back(std::move(b));
  }
  if (held < 0) {
    grip_leg_ = -1;
    return out;
  }
  const std::string name = "leg" + std::to_string(held);
  if (grip_leg_ != held) {
    // the grasp just happened: the leg is where the robot closed its hand on it, noted in
    // the nearest link's frame
    for (const sim::BodyPose& b : world.snapshot()) {
      if (b.name != name) continue;
      const Eigen::Vector3d c = world.leg_pose(held).translation();
      double best = std::numeric_limits<double>::infinity();
      for (int l = 0; l < model.num_links(); ++l) {
        const double d = (X_WL[l].translation() - c).norm();
        if (d < best) best = d, grip_link_ = l;
      }
      X_LB = X_WL[grip_link_].inverse() * b.X_WB;
      grip_leg_ = held;
    }
  }
  if (grip_leg_ == held) {
    render::Body b;
    b.name = name;
    b.mesh = "leg.glb";
    b.X_WB = X_WL[grip_link_] * X_LB;
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace perception
