// The detector with the robot's known occluders (src/vision/gesture_detector.cpp, docs/vision.md
// "What Robin knows hides the hand"): a hand that a body the robot knows lies in front of (the
// leg it holds, its own arm), blanked from the depth, is seen in pieces either side of it; the
// pieces are one hand, and the pixels hidden between them are completed at the depth across
// them. An occluder behind the hand hides nothing, and joins nothing.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "perception/self_filter.h"
#include "synthetic_frame.h"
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

TEST(VisionOccluders, AnOccluderBehindTheHandJoinsNothing) {
  const Scene s = scene(1.2);
  const vision::GestureDetector det(options());
  const vision::HandObservation plain = det.observe(s.bgr, s.depth, camera());
  const std::vector<vision::HandObservation> with =
      det.observe_candidates(s.bgr, s.depth, camera(), s.occluders);
  ASSERT_TRUE(plain.found);
  ASSERT_FALSE(with.empty());
  // the hand is whole (the bar is behind it) and read the same either way
  EXPECT_GE(plain.pixels, 0.97 * count(s.hand));
  EXPECT_EQ(with.front().pixels, plain.pixels);
  EXPECT_EQ(with.front().completed, 0);
  EXPECT_EQ(count(with.front().mask != plain.mask), 0);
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
