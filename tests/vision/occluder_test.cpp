// The detector with the robot's known occluders (src/vision/gesture_detector.cpp, docs/vision.md
// "What Robin knows hides the hand"): a hand that a body the robot knows lies in front of (the
// leg it holds, its own arm), blanked from the depth, is seen in pieces either side of it; the
// pieces are one hand, and the pixels hidden between them are completed at the depth across
// them. An occluder behind the hand hides nothing, and joins nothing.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "perception/self_filter.h"
#include "synthetic_frame.h"
#include "vision/detector_model.h"
#include "vision/gesture_detector.h"

namespace {

constexpr double kHandZ = 0.8;

struct Scene {
  cv::Mat bgr, depth, occluders;
  cv::Mat hand;  // where the hand is, hidden or not
  cv::Mat band;  // where the occluder is
};

// a skin-coloured hand (a palm and three fingers) 0.8 m from the camera in front of a grey wall,
// and a wooden bar across it: in front of the hand (occluder_z < 0.8) it hides the hand's
// middle, and the robot, which knows it, has blanked its pixels from the depth
Scene scene(double occluder_z) {
  Scene s;
  const cv::Size size(640, 480);
  s.bgr = cv::Mat(size, CV_8UC3, cv::Scalar(128, 128, 128));
  s.depth = cv::Mat(size, CV_32FC1, cv::Scalar(2.0));
  s.hand = cv::Mat::zeros(size, CV_8UC1);
  cv::ellipse(s.hand, cv::Point(320, 260), cv::Size(34, 42), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  for (int f = 0; f < 3; ++f)
    cv::rectangle(s.hand, cv::Rect(296 + 18 * f, 170, 12, 60), cv::Scalar(255), cv::FILLED);
  s.bgr.setTo(cv::Scalar(90, 120, 200), s.hand);  // a skin tone
  s.depth.setTo(kHandZ, s.hand);
  s.band = cv::Mat::zeros(size, CV_8UC1);
  cv::line(s.band, cv::Point(230, 300), cv::Point(420, 200), cv::Scalar(255), 18);
  s.occluders = cv::Mat::zeros(size, CV_32FC1);
  s.occluders.setTo(occluder_z, s.band);
  if (occluder_z < kHandZ) {
    s.bgr.setTo(cv::Scalar(110, 170, 215), s.band);  // wood, of a skin-like hue
    s.depth.setTo(0.0, s.band);                      // blanked by the robot
  } else {
    cv::Mat behind = s.band & ~s.hand;
    s.bgr.setTo(cv::Scalar(110, 170, 215), behind);
    s.depth.setTo(0.0, behind);
  }
  return s;
}

using synthetic::camera;
using synthetic::count;
using synthetic::options;

TEST(VisionOccluders, TheHandsPiecesEitherSideOfAKnownOccluderAreOneHand) {
  const Scene s = scene(0.55);
  const vision::GestureDetector det(options());
  const int whole = count(s.hand), seen = count(s.hand & ~s.band);
  ASSERT_GT(whole - seen, 1000) << "the bar hides a good part of the hand";

  // without what the robot knows: one piece alone
  cv::Mat pieces;
  ASSERT_EQ(cv::connectedComponents(s.hand & ~s.band, pieces, 8), 3) << "two pieces";
  const vision::HandObservation alone = det.observe(s.bgr, s.depth, camera());
  ASSERT_TRUE(alone.found);
  EXPECT_NE(count(alone.mask & (pieces == 1)) > 0, count(alone.mask & (pieces == 2)) > 0);
  EXPECT_LT(alone.pixels, 0.8 * seen);
  EXPECT_EQ(alone.completed, 0);

  // with it: both pieces, and what the bar hides between them, completed
  const std::vector<vision::HandObservation> with =
      det.observe_candidates(s.bgr, s.depth, camera(), s.occluders);
  ASSERT_FALSE(with.empty());
  const vision::HandObservation& h = with.front();
  EXPECT_GE(h.pixels, 0.97 * whole);
  EXPECT_LE(h.pixels, 1.02 * whole);
  // (88 % measured: where the bar crosses the outline, a hidden run along a row or column has
  // the hand at one end only, and is left out)
  EXPECT_GE(h.completed, 0.85 * (whole - seen));
  EXPECT_GE(count(h.mask & s.hand & s.band), 0.85 * (whole - seen));
  // nothing of the bar beyond the hand's outline is taken for the hand (the grown margin aside)
  EXPECT_LE(count(h.mask & ~s.hand), 0.02 * whole);
  // the completed pixels lie at the hand's depth, not at the bar's or the camera's
  ASSERT_FALSE(h.points_W.empty());
  for (const Eigen::Vector3d& p : h.points_W) ASSERT_NEAR(p.z(), kHandZ, 1e-4);
}

// the same hand and a round bar across it, 2 cm in radius (a leg), whose depth is a cylinder's:
// at its axis's depth (axis_z) at its outline and 2 cm nearer along its middle
Scene round_bar(double axis_z) {
  Scene s = scene(axis_z < kHandZ ? 0.55 : 1.2);
  const double r_px = 0.02 * synthetic::camera().fx / axis_z;
  const cv::Point2d a(230, 300), b(420, 200);
  const cv::Point2d d = (b - a) / cv::norm(b - a);
  s.band.setTo(0);
  s.occluders.setTo(0);
  for (int r = 0; r < s.band.rows; ++r)
    for (int c = 0; c < s.band.cols; ++c) {
      const cv::Point2d p(c - a.x, r - a.y);
      const double along = p.dot(d), across = std::abs(p.x * d.y - p.y * d.x);
      if (along < 0 || along > cv::norm(b - a) || across >= r_px) continue;
      const double y = across / r_px;
      const float z = static_cast<float>(axis_z - 0.02 * std::sqrt(1.0 - y * y));
      if (z >= kHandZ && s.hand.at<uchar>(r, c)) continue;  // the hand in front
      s.band.at<uchar>(r, c) = 255;
      s.occluders.at<float>(r, c) = z;
    }
  s.bgr = cv::Mat(s.hand.size(), CV_8UC3, cv::Scalar(128, 128, 128));
  s.bgr.setTo(cv::Scalar(90, 120, 200), s.hand);
  s.depth = cv::Mat(s.hand.size(), CV_32FC1, cv::Scalar(2.0));
  s.depth.setTo(kHandZ, s.hand);
  s.bgr.setTo(cv::Scalar(110, 170, 215), s.band);
  s.depth.setTo(0.0, s.band);
  return s;
}

// A leg held just in front of the hand, its axis at the hand's depth: its outline is no nearer
// than the hand, its middle 2 cm nearer, and it hides the hand across its whole width. Before
// 24 December the pieces were joined only where the occluder lay 2 cm in front, judged by its
// median depth, and the hand was read from one piece (held-out seed 9's sample 2388, a
// pointing hand behind the leg Robin held, read as no hand)
TEST(VisionOccluders, AHandJustBehindTheLegItsPiecesAreOneCandidate) {
  const Scene s = round_bar(kHandZ);
  const vision::GestureDetector det(options());
  const int whole = count(s.hand), seen = count(s.hand & ~s.band);
  cv::Mat pieces;
  ASSERT_EQ(cv::connectedComponents(s.hand & ~s.band, pieces, 8), 3) << "two pieces";
  ASSERT_GT(whole - seen, 1000) << "the leg hides a good part of the hand";
  const std::vector<vision::HandObservation> with =
      det.observe_candidates(s.bgr, s.depth, camera(), s.occluders);
  ASSERT_FALSE(with.empty());
  const vision::HandObservation& h = with.front();
  EXPECT_GT(count(h.mask & (pieces == 1)), 0);
  EXPECT_GT(count(h.mask & (pieces == 2)), 0);
  EXPECT_GE(h.pixels, 0.95 * whole);
  EXPECT_GE(h.completed, 0.85 * (whole - seen));
  EXPECT_LE(count(h.mask & ~s.hand), 0.02 * whole);
}

// the hand of a scene whose occluder lies behind it is read the same with the occluders
// given as without them: nothing joined, nothing completed
void expect_read_as_without_occluders(const Scene& s) {
  const vision::GestureDetector det(options());
  const vision::HandObservation plain = det.observe(s.bgr, s.depth, camera());
  const std::vector<vision::HandObservation> with =
      det.observe_candidates(s.bgr, s.depth, camera(), s.occluders);
  ASSERT_TRUE(plain.found);
  ASSERT_FALSE(with.empty());
  // the hand is whole (the bar is behind it)
  EXPECT_GE(plain.pixels, 0.97 * count(s.hand));
  EXPECT_EQ(with.front().pixels, plain.pixels);
  EXPECT_EQ(with.front().completed, 0);
  EXPECT_EQ(count(with.front().mask != plain.mask), 0);
}

// a round bar whose front lies behind the hand hides nothing of it, and joins nothing
TEST(VisionOccluders, ARoundBarJustBehindTheHandJoinsNothing) {
  const Scene s = round_bar(kHandZ + 0.025);
  ASSERT_EQ(count(s.hand & s.band), 0) << "the hand is whole, in front of the bar";
  expect_read_as_without_occluders(s);
}

TEST(VisionOccluders, AnOccluderBehindTheHandJoinsNothing) {
  expect_read_as_without_occluders(scene(1.2));
}

// the features that say what hides the hand (hand_shape.cpp, feature version 4): the share
// of its pixels completed, the share of its outline that borders a known occluder, and that
// outline's direction from the centroid across the line of sight (right, up)
struct Hidden {
  double completed, bordered, right, up;
};
Hidden hidden_features(const vision::HandObservation& h) {
  using namespace vision::detail;
  const float* g = h.features.data() + 2 * kGrid * kGrid + 10;
  return {g[0], g[1], g[2], g[3]};
}

TEST(VisionOccluders, TheFeaturesTellWhereAKnownOccluderHidesTheHand) {
  const vision::GestureDetector det(options());
  // the bar across the hand's middle: much of it completed, and the outline borders the bar
  // where the completion stops short of the outline (at both of its ends)
  {
    const Scene s = scene(0.55);
    const auto with = det.observe_candidates(s.bgr, s.depth, camera(), s.occluders);
    ASSERT_FALSE(with.empty());
    const Hidden f = hidden_features(with.front());
    EXPECT_NEAR(f.completed, double(with.front().completed) / with.front().pixels, 1e-6);
    EXPECT_GT(f.completed, 0.15);
    EXPECT_GT(f.bordered, 0.0);
    // seen without what Robin knows: nothing hidden, nothing completed
    const Hidden plain = hidden_features(det.observe(s.bgr, s.depth, camera()));
    EXPECT_EQ(plain.completed, 0.0);
    EXPECT_EQ(plain.bordered, 0.0);
    EXPECT_EQ(plain.right, 0.0);
    EXPECT_EQ(plain.up, 0.0);
  }
  // Robin's forearm in front of the hand's lower half: nothing to complete (no hand below
  // it), a good part of the outline borders it, and the hidden side is down
  {
    Scene s = scene(1.2);
    s.band.setTo(0);
    s.band(cv::Rect(240, 262, 160, 80)).setTo(255);
    s.occluders.setTo(0);
    s.occluders.setTo(0.55, s.band);
    s.bgr.setTo(cv::Scalar(30, 110, 240), s.band);
    s.depth.setTo(0.0, s.band);
    const auto with = det.observe_candidates(s.bgr, s.depth, camera(), s.occluders);
    ASSERT_FALSE(with.empty());
    const Hidden f = hidden_features(with.front());
    EXPECT_EQ(f.completed, 0.0);
    EXPECT_GT(f.bordered, 0.1);
    // down the image, in the hand's frame across the line of sight (this camera's frame is
    // the world's, so world up is nearly along its line of sight, and the frame's up is
    // whatever of it lies across)
    const vision::HandObservation& h = with.front();
    const vision::detail::Frame3 fr = vision::detail::view_frame(h.centroid_W, camera());
    const Eigen::Vector3d down = Eigen::Vector3d::UnitY();
    const double dr = down.dot(fr.right), du = down.dot(fr.up), n = std::hypot(dr, du);
    EXPECT_GT((f.right * dr + f.up * du) / n, 0.95);
    EXPECT_NEAR(std::hypot(f.right, f.up), 1.0, 1e-6);
  }
}

TEST(VisionOccluders, OccludersOfAnotherSizeAreRefused) {
  const Scene s = scene(0.55);
  const vision::GestureDetector det(options());
  EXPECT_THROW(det.observe_candidates(s.bgr, s.depth, camera(), cv::Mat::zeros(10, 10, CV_32FC1)),
               std::invalid_argument);
}

// perception::self_filter_mask, the loop's and the datasets' blanking: Robin's body where it
// is seen (its model's depth), grown by a pixel, is blanked and is an occluder; a hand in
// front of it is neither; the empty workspace is blanked where seen at or beyond its depth
TEST(VisionOccluders, TheSelfFilterBlanksWhatRobinKnowsAndHandsOverItsBodies) {
  const cv::Size size(40, 30);
  cv::Mat seen(size, CV_32FC1, cv::Scalar(2.0)), bodies = cv::Mat::zeros(size, CV_32FC1);
  cv::Mat workspace(size, CV_32FC1, cv::Scalar(2.0));
  const cv::Rect arm(5, 5, 10, 10), hand(8, 8, 3, 3), user(25, 5, 10, 20);
  bodies(arm).setTo(1.0);
  seen(arm).setTo(1.005);  // the arm where the model says, within the sensor's noise
  seen(hand).setTo(0.7);   // a hand held in front of it
  seen(user).setTo(1.5);   // the user, in front of the empty workspace
  cv::Mat occluders;
  const perception::SensorSpec sensor;
  const cv::Mat m = perception::self_filter_mask(seen, bodies, workspace, 0.03, sensor, occluders);
  EXPECT_EQ(m.at<uchar>(6, 6), 255);                  // the arm
  EXPECT_FLOAT_EQ(occluders.at<float>(6, 6), 1.0f);   // and its model depth handed over
  EXPECT_EQ(m.at<uchar>(9, 9), 0);                    // the hand in front of it stays
  EXPECT_EQ(occluders.at<float>(9, 9), 0.0f);
  EXPECT_EQ(m.at<uchar>(0, 0), 255);                  // the empty workspace
  EXPECT_EQ(m.at<uchar>(15, 30), 0);                  // the user stays
  EXPECT_EQ(occluders.at<float>(15, 30), 0.0f);
  EXPECT_EQ(cv::countNonZero(occluders), 100 - 9);   // the arm less the hand
  EXPECT_THROW(perception::self_filter_mask(seen, bodies(cv::Rect(0, 0, 4, 4)), workspace, 0.03,
                                            sensor, occluders),
               std::invalid_argument);
}

}  // namespace
