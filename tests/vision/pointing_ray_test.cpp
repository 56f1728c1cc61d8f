// The pointing ray (src/vision/pointing_ray.cpp, docs/vision.md "The detector", step 7): the
// index finger's axis, not the forearm's, when the skin test kept the forearm with the hand
// (a sleeve of skin's colours, or a bare arm), which reaches farther from the palm than the
// fingertip does: the tip ends a thin stretch, below the palm.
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

// a hand's points as seen from 1 m along x: a palm 4.5 cm in radius round its core (1, 0, 1)
std::vector<Vector3d> palm(const Vector3d& core) {
  std::vector<Vector3d> pts;
  for (double y = -0.045; y <= 0.045; y += 0.004)
    for (double z = -0.045; z <= 0.045; z += 0.004)
      if (y * y + z * z <= 0.045 * 0.045) pts.push_back(core + Vector3d(0, y, z));
  return pts;
}

vision::detail::Frame3 frame_at(const Vector3d& core) {
  vision::detail::Frame3 f;
  f.c = core;
  f.v = Vector3d::UnitX();
  f.up = Vector3d::UnitZ();
  f.right = f.v.cross(f.up);
  return f;
}

// a palm with the index finger out of it, down and to one side (to 11 cm from the core, 1.6
// cm wide), and 19 cm of the forearm (as the wrist cut keeps it), `half` wide, along
// `forearm`: the forearm's end is the farthest point from the core (the ray drawn to it was
// the bug), and the ray fitted to the points runs along the finger (within 3°), its origin on
// the finger between the knuckles and the tip
void expect_the_fingers_ray(const Vector3d& forearm, double half) {
  const Vector3d core(1.0, 0.0, 1.0), finger = Vector3d(0, 0.5, -1).normalized();
  std::vector<Vector3d> pts = palm(core);
  strip(pts, core, finger, 0.04, 0.11, 0.008);
  strip(pts, core, forearm, 0.04, 0.19, half);
  Vector3d far = core;
  for (const Vector3d& p : pts)
    if ((p - core).norm() > (far - core).norm()) far = p;
  ASSERT_GT((far - core).normalized().dot(forearm), 0.9);
  std::vector<Vector3d> scratch;
  const auto ray = vision::detail::pointing_ray(pts, core, frame_at(core), Vector3d::Zero(), scratch);
  ASSERT_TRUE(ray.has_value());
  EXPECT_GT(ray->dir_W.dot(finger), std::cos(3 * M_PI / 180)) << ray->dir_W.transpose();
  const double along = (ray->origin_W - core).dot(finger);
  EXPECT_GT(along, 0.045);
  EXPECT_LT(along, 0.11);
}

// the forearm 6 cm wide, down to the other side: only the finger is thin
TEST(VisionPointingRay, TheRayFollowsTheFingerNotTheForearmThatReachesFarther) {
  expect_the_fingers_ray(Vector3d(0, -1, -0.3).normalized(), 0.03);
}

// the forearm up and back: as it recedes from the camera towards the user's shoulder it is
// seen edge on, as thin as a finger (1.2 cm here), but every target lies on the table below
// the hand, so the tip is below the palm's core and the ray descends
TEST(VisionPointingRay, AForearmAboveThePalmIsNotTheFingerHoweverThin) {
  expect_the_fingers_ray(Vector3d(0, -0.6, 1).normalized(), 0.006);
}

// Rendered: held-out users (seed 14) pointing with the forearm in a sleeve that the skin test
// keeps with the hand (samples 48, 150, 210, 270, 360 and 468), read as pointing with 0.88 to
// 0.97 of the votes. Their rays followed the forearm and met no table point (the farthest hand
// point from the palm's core is the forearm's end, 0.15 to 0.22 m away); now each meets the
// table within 12 cm of the aimed point, the radius within which the robot takes a target
// (1.6 to 5.1 cm measured; with the farthest point as the tip, none does: checked). Since
// the fourteenth pass the wrist cut takes the forearm off three of them at the wrist (their
// farthest point 0.10 to 0.13 m from the core; the hand_shape.cpp band); in the other three
// it is still in the mask (0.14 to 0.18 m), and the ray still follows the finger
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
  EXPECT_GE(forearm, 3);
  EXPECT_GE(met, 5);
}

}  // namespace

namespace {

// Rendered: a held-out user (seed 17, sample 366) pointing with 55 % of the hand seen, the
// rest behind the leg Robin holds, read as pointing with 0.41 of the votes (grasp 0.40). A pointing
// reading needs 0.35 (DetectorOptions::pointing_threshold), the other classes 0.45: in the
// loop a pointing reading must also aim within 12 cm of a target the robot knows, and while it
// waits for feedback it is no answer (docs/vision.md, the sixteenth pass). At 0.45 it is a
// discard and the user points again
TEST(VisionPointingRay, APointingHandReadWithLessThanTheOtherClassesThresholdIsRead) {
  vision::DetectorOptions opt;
  opt.face_W = sim::SceneSpec{}.user_face;
  const vision::GestureDetector det = vision::GestureDetector::load(
      std::string(PILSIM_SOURCE_DIR) + "/assets/models/gesture_detector.yml.gz", opt);
  app::GestureScene scene{app::Scenario{}};
  const auto s = scene.sample(17, 366, perception::Split::held_out, perception::SensorSpec{});
  ASSERT_EQ(s.view.truth.gesture, sim::Gesture::pointing);
  const app::RobotDepth r =
      app::robot_depth(s.view.frame.depth, s.known, s.workspace, perception::SensorSpec{});
  const vision::PinholeCamera cam = perception::pinhole(s.view.camera);
  const vision::HandDetection d = det.detect(s.view.frame.rgb, r.depth, cam, det.options(), r.occluders);
  ASSERT_EQ(d.best, vision::kPointing);
  EXPECT_GE(d.confidence, det.options().pointing_threshold);
  EXPECT_LT(d.confidence, det.options().confidence_threshold);
  EXPECT_EQ(d.gesture, vision::kPointing);
  vision::DetectorOptions strict = det.options();
  strict.pointing_threshold = strict.confidence_threshold;
  const vision::HandDetection ds = det.detect(s.view.frame.rgb, r.depth, cam, strict, r.occluders);
  EXPECT_EQ(ds.best, vision::kPointing);
  EXPECT_EQ(ds.gesture, vision::kNone);
}

}  // namespace
