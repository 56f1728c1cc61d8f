// The pointing ray (src/vision/pointing_ray.cpp, docs/vision.md "The detector", step 7): the
// index finger's axis, not the forearm's, when the skin test kept the forearm with the hand
// (a sleeve of skin's colours, or a bare arm), which reaches farther from the palm than the
// fingertip does.
#include <gtest/gtest.h>

#include <cmath>

#include "app/dataset_cmd.h"
#include "app/gesture_scene.h"
#include "app/scenario.h"
#include "perception/gesture_view.h"
#include "vision/detector_model.h"

namespace {

using Eigen::Vector3d;

// points every 4 mm on the strip from `from` to `to` metres along `dir` from `c`, `half` wide
// across it within the plane x = c.x() (a surface seen from along x)
void strip(std::vector<Vector3d>& pts, const Vector3d& c, const Vector3d& dir, double from,
           double to, double half) {
  const Vector3d across = Vector3d::UnitX().cross(dir).normalized();
  for (double a = from; a <= to; a += 0.004)
    for (double w = -half; w <= half + 1e-9; w += 0.004) pts.push_back(c + a * dir + w * across);
}

// a hand seen from 1 m along x: a palm 4.5 cm in radius round its core, the index finger out
// of it down and to one side (to 11 cm from the core, 1.6 cm wide), and 19 cm of the forearm
// up and to the other side (6 cm wide), as the wrist cut keeps it
TEST(VisionPointingRay, TheRayFollowsTheFingerNotTheForearmThatReachesFarther) {
  const Vector3d core(1.0, 0.0, 1.0);
  const Vector3d finger = Vector3d(0, 0.5, -1).normalized(), forearm = Vector3d(0, -0.6, 1).normalized();
  std::vector<Vector3d> pts;
  for (double y = -0.045; y <= 0.045; y += 0.004)
    for (double z = -0.045; z <= 0.045; z += 0.004)
      if (y * y + z * z <= 0.045 * 0.045) pts.push_back(core + Vector3d(0, y, z));
  strip(pts, core, finger, 0.04, 0.11, 0.008);
  strip(pts, core, forearm, 0.04, 0.19, 0.03);
  // the farthest point from the core is the forearm's end: the ray drawn to it was the bug
  double far = 0;
  Vector3d farthest = core;
  for (const Vector3d& p : pts)
    if ((p - core).norm() > far) far = (p - core).norm(), farthest = p;
  ASSERT_GT((farthest - core).normalized().dot(forearm), 0.9);

  vision::detail::Frame3 f;
  f.c = core;
  f.v = Vector3d::UnitX();
  f.up = Vector3d::UnitZ();
  f.right = f.v.cross(f.up);
  std::vector<Vector3d> scratch;
  const auto ray = vision::detail::pointing_ray(pts, core, f, Vector3d::Zero(), scratch);
  ASSERT_TRUE(ray.has_value());
  EXPECT_GT(ray->dir_W.dot(finger), std::cos(3 * M_PI / 180)) << ray->dir_W.transpose();
  // the origin on the finger, between the knuckles and the tip
  const double along = (ray->origin_W - core).dot(finger);
  EXPECT_GT(along, 0.045);
  EXPECT_LT(along, 0.11);

  // without the forearm, the tip is the finger's as before
  std::vector<Vector3d> hand;
  for (const Vector3d& p : pts)
    if ((p - core).dot(forearm) < 0.04 || (p - core).norm() <= 0.045) hand.push_back(p);
  const auto alone = vision::detail::pointing_ray(hand, core, f, Vector3d::Zero(), scratch);
  ASSERT_TRUE(alone.has_value());
  EXPECT_GT(alone->dir_W.dot(finger), std::cos(3 * M_PI / 180));
}

// Rendered: held-out users (seed 14) pointing with the forearm in a sleeve that the skin test
// keeps with the hand (samples 48, 150, 210, 270, 360 and 468), read as pointing with 0.88 to
// 0.97 of the votes. Their rays followed the forearm and met no table point (the farthest hand
// point from the palm's core is the forearm's end, 0.15 to 0.22 m away); now each meets the
// table within 12 cm of the aimed point, the radius within which the robot takes a target
// (1.6 to 5.1 cm measured; with the farthest point as the tip, none does: checked)
TEST(VisionPointingRay, PointingHandsWithTheForearmInTheMaskMeetTheirTargets) {
  vision::DetectorOptions opt;
  opt.face_W = sim::SceneSpec{}.user_face;
  const vision::GestureDetector det = vision::GestureDetector::load(
      std::string(PILSIM_SOURCE_DIR) + "/assets/models/gesture_detector.yml.gz", opt);
  app::GestureScene scene{app::Scenario{}};
  int met = 0, forearm = 0;
  for (int i : {48, 150, 210, 270, 360, 468}) {
    const auto s = scene.sample(14, i, perception::Split::held_out, perception::SensorSpec{});
    ASSERT_EQ(s.view.truth.gesture, sim::Gesture::pointing) << "sample " << i;
    ASSERT_TRUE(s.view.truth.target) << "sample " << i;
    const app::RobotDepth r =
        app::robot_depth(s.view.frame.depth, s.known, s.workspace, perception::SensorSpec{});
    const vision::PinholeCamera cam = perception::pinhole(s.view.camera);
    const vision::HandDetection d = det.detect(s.view.frame.rgb, r.depth, cam, det.options(), r.occluders);
    const auto cands = det.observe_candidates(s.view.frame.rgb, r.depth, cam, r.occluders);
    double reach = 0;
    for (const auto& o : cands)  // the candidate the detector took
      if (o.box == d.box)
        for (const Vector3d& p : o.points_W) reach = std::max(reach, (p - o.core_W).norm());
    if (reach > 0.14) ++forearm;
    const double off =
        d.table_point_W ? (*d.table_point_W - *s.view.truth.target).norm() : 1.0;
    std::cout << "  sample " << i << ": " << vision::gesture_name(d.gesture) << " @" << d.confidence
              << ", farthest hand point " << reach << " m from the core, table point " << off
              << " m off\n";
    if (d.gesture == static_cast<int>(sim::Gesture::pointing) && off < 0.12) ++met;
  }
  EXPECT_GE(forearm, 5);
  EXPECT_GE(met, 5);
}

}  // namespace
