#include "app/view/cue.h"

#include <cmath>

namespace app::view {

std::string action_words(const std::string& a) {
  if (a == "open") return "open the hand";
  if (a == "close") return "close the hand";
  if (a == "object") return "reach the pointed leg";
  if (a == "human") return "bring the leg to your palm";
  if (a == "location") return "bring the leg to the pointed place";
  return a;
}

Eigen::Vector3d cue_colour(const std::string& g) {
  if (g == "hand") return {0.95, 0.55, 0.10};
  if (g == "object") return {1.00, 0.85, 0.10};
  if (g == "palm") return {0.20, 0.80, 0.30};
  if (g == "position") return {0.15, 0.60, 1.00};
  return {0.90, 0.20, 0.75};  // face
}

Cue make_cue(const sim::SimWorld& sim, const task::TableAssembly& task, int e, int announced,
             bool after_action, const CueTargets& targets) {
  Cue c;
  const pil::Vocabulary& v = task.vocabulary().vocab();
  if (e < 0 || e >= v.num_gazes()) return c;
  c.valid = true;
  c.gaze = e;
  c.gaze_name = v.gaze(e);
  c.after_action_gaze = after_action;
  const sim::SceneSpec& sc = sim.scene();
  const robot::RobotModel& m = sim.model();
  c.eyes = 0.5 * (sim.link_pose(m.link("left_eye_camera")).translation() +
                  sim.link_pose(m.link("right_eye_camera")).translation());
  // the targets PhysicalWorld::gaze aims at (the hand: the grasp frame where it now is)
  c.target = targets.face.value_or(sc.user_face);
  if (c.gaze_name == "hand") {
    c.target = sim.link_pose(m.link("left_grasp")).translation();
  } else if (c.gaze_name == "object") {
    c.leg = task.object_target();
    if (c.leg >= 0) c.target = sim.leg_pose(c.leg).translation();
  } else if (c.gaze_name == "palm") {
    c.target = targets.palm.value_or(sc.user_palm_handover);
  } else if (c.gaze_name == "position") {
    c.target = sc.location(task.location_target());
  }
  if (announced >= 0 && e != v.ready_gaze()) {
    c.action = announced;
    c.action_name = v.action(announced);
    c.caption = c.gaze_name + " gaze: announces '" + c.action_name + "' (" +
                action_words(c.action_name) + ")";
  } else if (after_action && announced >= 0) {
    c.action = announced;
    c.action_name = v.action(announced);
    c.caption = "face gaze: waiting for your feedback on '" + c.action_name + "'";
  } else {
    c.caption = c.gaze_name + " gaze: ready for your next gesture";
  }
  return c;
}

std::vector<render::Body> cue_bodies(const Cue& cue) {
  std::vector<render::Body> out;
  if (!cue.valid) return out;
  const Eigen::Vector3d col = cue_colour(cue.gaze_name);
  const Eigen::Vector3d d = cue.target - cue.eyes;
  const double len = d.norm();
  if (len < 1e-6) return out;
  const Eigen::Vector3d z = d / len;
  // the ray: a thin cylinder (unit along z) from the eyes to just short of the target
  render::Body ray;
  ray.name = "cue/ray";
  ray.mesh = "primitive:cylinder";
  ray.X_WB.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), z)
                          .toRotationMatrix();
  const double ray_len = std::max(0.0, len - 0.05);
  ray.X_WB.translation() = cue.eyes + z * (ray_len / 2);
  ray.scale = Eigen::Vector3d(0.012, 0.012, ray_len);
  ray.colour = col;
  ray.unlit = true;
  out.push_back(ray);
  // a ring of beads about the target, across the ray
  Eigen::Vector3d u = z.cross(Eigen::Vector3d::UnitZ());
  if (u.norm() < 1e-3) u = Eigen::Vector3d::UnitX();
  u.normalize();
  const Eigen::Vector3d w = z.cross(u);
  const double r = cue.gaze_name == "face" ? 0.16 : 0.09;
  const int n = 16;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    render::Body b;
    b.name = "cue/ring" + std::to_string(i);
    b.mesh = "primitive:sphere";
    b.X_WB.translation() = cue.target + r * (std::cos(a) * u + std::sin(a) * w);
    b.scale = Eigen::Vector3d::Constant(0.024);
    b.colour = col;
    b.unlit = true;
    out.push_back(b);
  }
  return out;
}

void highlight_target(const Cue& cue, std::vector<render::Body>& bodies) {
  if (!cue.valid || cue.leg < 0) return;
  const std::string name = "leg" + std::to_string(cue.leg);
  for (render::Body& b : bodies)
    if (b.name == name) b.colour = cue_colour(cue.gaze_name);
}

}  // namespace app::view
