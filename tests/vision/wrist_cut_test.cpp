// The wrist cut (src/vision/hand_shape.cpp, docs/vision.md "The detector", step 3): where the
// skin test kept the forearm with the hand (a sleeve of skin's hue, a bare arm), the band of
// one width that runs from the arm's end of the hand is the forearm, and the hand is kept to
// where it ends, at the wrist. Synthetic silhouettes on a plane 1 m from the camera (1 cm is 5
// pixels), as the detector's points and mask of a candidate.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "synthetic_frame.h"
#include "vision/detector_model.h"

namespace {

using Eigen::Vector3d;

constexpr double kZ = 1.0;
constexpr int kCx = 320, kCy = 240;
constexpr int kPxPerCm = 5;

// the observation of a silhouette drawn into `mask` (CV_8UC1) on the plane z = kZ
vision::HandObservation observe(const cv::Mat& mask, cv::Mat& z, const vision::PinholeCamera& cam) {
  vision::HandObservation obs;
  obs.mask = mask.clone();
  z = cv::Mat(mask.size(), CV_32FC1, cv::Scalar(0));
  z.setTo(kZ, mask);
  obs.box = cv::boundingRect(mask);
  obs.pixels = cv::countNonZero(mask);
  Vector3d sum = Vector3d::Zero();
  for (int r = 0; r < mask.rows; ++r)
    for (int c = 0; c < mask.cols; ++c)
      if (mask.at<uchar>(r, c)) {
        obs.points_W.push_back(cam.unproject(c, r, kZ));
        sum += obs.points_W.back();
      }
  obs.centroid_W = sum / static_cast<double>(obs.points_W.size());
  obs.found = true;
  return obs;
}

// the mask's pixels right of column u
int right_of(const cv::Mat& mask, int u) {
  return cv::countNonZero(mask(cv::Rect(u + 1, 0, mask.cols - u - 1, mask.rows)));
}

// the user's face (the synthetic camera's world is its own frame: x right, y down), 0.5 m to
// one side of the hand: the hand's end nearer it is the arm's
std::optional<Vector3d> face_to(int side) { return Vector3d(0.5 * side, 0.0, 1.2); }

// a fist 9 cm across and 11 cm of the forearm, 5 cm wide, out of it to the right: 20.5 cm in
// all, no longer than a hand, so only the band says the forearm is there
cv::Mat fist_and_forearm() {
  cv::Mat m(480, 640, CV_8UC1, cv::Scalar(0));
  cv::circle(m, {kCx, kCy}, 9 * kPxPerCm / 2, 255, cv::FILLED);
  cv::rectangle(m, cv::Rect(kCx + 4 * kPxPerCm, kCy - 5 * kPxPerCm / 2, 12 * kPxPerCm, 5 * kPxPerCm),
                255, cv::FILLED);
  return m;
}

// The forearm is cut at the wrist: what lies beyond the fist's outline by more than a
// centimetre (past the 9 cm the hand keeps at least) is gone, and the fist is whole
TEST(VisionWristCut, AForearmBandFromTheArmsEndIsCutAtTheWrist) {
  const vision::PinholeCamera cam = synthetic::camera();
  const cv::Mat m = fist_and_forearm();
  cv::Mat z;
  vision::HandObservation obs = observe(m, z, cam);
  const int fist = cv::countNonZero(m) - right_of(m, kCx + 9 * kPxPerCm / 2);
  ASSERT_GT(right_of(m, kCx + 6 * kPxPerCm), 8 * 5 * kPxPerCm * kPxPerCm);
  vision::detail::cut_at_wrist(obs, z, cam, face_to(+1));
  EXPECT_EQ(right_of(obs.mask, kCx + 6 * kPxPerCm), 0);
  EXPECT_GE(obs.pixels, fist);
  EXPECT_EQ(obs.pixels, cv::countNonZero(obs.mask));
  EXPECT_LT(obs.pixels, cv::countNonZero(m) - 8 * 5 * kPxPerCm * kPxPerCm);
  EXPECT_EQ(obs.points_W.size(), static_cast<std::size_t>(obs.pixels));
  EXPECT_LT(obs.centroid_W.x(), 0.015);  // the fist's, not pulled towards the arm
}

// With the user on the other side the band is the hand's end (as fingers held together would
// be), not the arm's: nothing is cut
TEST(VisionWristCut, ABandAtTheHandsEndIsLeft) {
  const vision::PinholeCamera cam = synthetic::camera();
  const cv::Mat m = fist_and_forearm();
  cv::Mat z;
  vision::HandObservation obs = observe(m, z, cam);
  vision::detail::cut_at_wrist(obs, z, cam, face_to(-1));
  EXPECT_EQ(cv::countNonZero(obs.mask), cv::countNonZero(m));
  EXPECT_EQ(obs.pixels, cv::countNonZero(m));
}

// A pointing hand with no forearm: its palm (7 cm wide, 8 long) is a band of one width at
// the arm's end too, but nothing beyond it is wider (only the finger, 1.6 cm): the palm is
// the hand, not a forearm, and is kept (cutting it left 9 cm: the finger and a strip)
TEST(VisionWristCut, APalmAsWideAsTheHandIsNoForearm) {
  const vision::PinholeCamera cam = synthetic::camera();
  cv::Mat m(480, 640, CV_8UC1, cv::Scalar(0));
  cv::rectangle(m, cv::Rect(kCx, kCy - 7 * kPxPerCm / 2, 8 * kPxPerCm, 7 * kPxPerCm), 255,
                cv::FILLED);
  cv::rectangle(m, cv::Rect(kCx - 7 * kPxPerCm, kCy - 4, 7 * kPxPerCm, 8), 255, cv::FILLED);
  cv::Mat z;
  vision::HandObservation obs = observe(m, z, cam);
  vision::detail::cut_at_wrist(obs, z, cam, face_to(+1));
  EXPECT_EQ(cv::countNonZero(obs.mask), cv::countNonZero(m));
}

// Without the face the robot does not know which end is the arm's: nothing is cut
TEST(VisionWristCut, WithoutTheFaceAHandsLengthIsLeftWhole) {
  const vision::PinholeCamera cam = synthetic::camera();
  const cv::Mat m = fist_and_forearm();
  cv::Mat z;
  vision::HandObservation obs = observe(m, z, cam);
  vision::detail::cut_at_wrist(obs, z, cam, std::nullopt);
  EXPECT_EQ(cv::countNonZero(obs.mask), cv::countNonZero(m));
}

}  // namespace
