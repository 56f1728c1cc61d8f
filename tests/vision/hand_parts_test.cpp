// The hand's candidate and parts at full resolution (src/vision/occluders.cpp and
// hand_parts.cpp, docs/vision.md "The detector", steps 2 and 3): a hand of which only pieces
// too small for a hand are seen either side of a known occluder is still a candidate; a
// finger held out in front of the palm, split from it by the depth jump where it leaves the
// palm, is the hand's; a larger skin part beside the hand is not; a hand seen edge on, split
// into pieces too small for a hand by its own depth jumps, is one candidate, and so is one
// whose edge pixels the sensor lost.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "synthetic_frame.h"
#include "vision/gesture_detector.h"

namespace {

const cv::Scalar kSkin(90, 120, 200), kWood(110, 170, 215);

using synthetic::camera;
using synthetic::count;
using synthetic::options;

TEST(VisionHandParts, PiecesTooSmallAloneAreOneCandidateBehindAKnownOccluder) {
  // a small hand 0.8 m away (a hand's least area, 0.0012 m^2, is 469 pixels there), and a
  // leg Robin holds, 0.25 m in front of it, across its middle: blanked, and an occluder
  const cv::Size size(640, 480);
  cv::Mat bgr(size, CV_8UC3, cv::Scalar(128, 128, 128)), depth(size, CV_32FC1, cv::Scalar(2.0));
  cv::Mat hand = cv::Mat::zeros(size, CV_8UC1), leg = cv::Mat::zeros(size, CV_8UC1);
  cv::ellipse(hand, cv::Point(320, 240), cv::Size(17, 21), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  cv::line(leg, cv::Point(250, 240), cv::Point(390, 240), cv::Scalar(255), 16);
  bgr.setTo(kSkin, hand);
  depth.setTo(0.8, hand);
  bgr.setTo(kWood, leg);
  depth.setTo(0.0, leg);
  cv::Mat occluders = cv::Mat::zeros(size, CV_32FC1);
  occluders.setTo(0.55, leg);
  cv::Mat pieces;
  ASSERT_EQ(cv::connectedComponents(hand & ~leg, pieces, 8), 3) << "two pieces";
  const int top = count(pieces == 1), bottom = count(pieces == 2);
  ASSERT_LT(top, 469);
  ASSERT_LT(bottom, 469);
  ASSERT_GT(top + bottom, 469);

  const vision::GestureDetector det(options());
  // without what Robin knows, neither piece is of a hand's size
  EXPECT_TRUE(det.observe_candidates(bgr, depth, camera()).empty());
  // with it, the pieces are one candidate, and one hand
  const std::vector<vision::HandObservation> with =
      det.observe_candidates(bgr, depth, camera(), occluders);
  ASSERT_EQ(with.size(), 1u);
  EXPECT_GT(count(with.front().mask & (pieces == 1)), 0.9 * top);
  EXPECT_GT(count(with.front().mask & (pieces == 2)), 0.9 * bottom);
  EXPECT_GT(with.front().completed, 0);
}

TEST(VisionHandParts, AHandMostlyHiddenByAKnownOccluderIsACandidateFromAThirdOfAHand) {
  // the same small hand, and Robin's forearm 0.25 m in front of it hiding all but its top:
  // what is seen is one piece of 297 pixels, and less its outline, which the depth cut takes,
  // 224 (measured): under half a hand's least area (234 pixels at 0.8 m) and over a third of
  // it (156). Before 24 December such a part was no candidate (held-out seed
  // 9's sample 169, a give_me palm seen edge on behind the leg Robin held, read as no hand)
  const cv::Size size(640, 480);
  cv::Mat bgr(size, CV_8UC3, cv::Scalar(128, 128, 128)), depth(size, CV_32FC1, cv::Scalar(2.0));
  cv::Mat hand = cv::Mat::zeros(size, CV_8UC1), arm = cv::Mat::zeros(size, CV_8UC1);
  cv::ellipse(hand, cv::Point(320, 240), cv::Size(17, 21), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  arm(cv::Rect(240, 232, 160, 75)).setTo(255);
  bgr.setTo(kSkin, hand);
  depth.setTo(0.8, hand);
  bgr.setTo(cv::Scalar(30, 110, 240), arm);  // Robin's orange
  depth.setTo(0.0, arm);
  cv::Mat occluders = cv::Mat::zeros(size, CV_32FC1);
  occluders.setTo(0.55, arm);
  const int seen = count(hand & ~arm);
  ASSERT_GT(seen, 234);
  ASSERT_LT(seen, 469);

  const vision::GestureDetector det(options());
  EXPECT_TRUE(det.observe_candidates(bgr, depth, camera()).empty());
  const std::vector<vision::HandObservation> with =
      det.observe_candidates(bgr, depth, camera(), occluders);
  ASSERT_EQ(with.size(), 1u);
  EXPECT_GT(count(with.front().mask & hand & ~arm), 0.9 * seen);
  EXPECT_LE(count(with.front().mask & ~hand), 0.05 * seen);
}

// a palm 0.8 m away, a finger from its lower edge held 5 cm nearer the camera (under a hand's
// least area: a small candidate, looked at after the palm), and the user's skin-coloured
// sleeve beside the palm, 6 cm behind it (within the hand's depth window)
struct Hand {
  cv::Mat bgr, depth, palm, finger, sleeve;
};
Hand hand_with_finger() {
  const cv::Size size(640, 480);
  Hand h;
  h.bgr = cv::Mat(size, CV_8UC3, cv::Scalar(128, 128, 128));
  h.depth = cv::Mat(size, CV_32FC1, cv::Scalar(2.0));
  h.palm = cv::Mat::zeros(size, CV_8UC1);
  h.finger = cv::Mat::zeros(size, CV_8UC1);
  h.sleeve = cv::Mat::zeros(size, CV_8UC1);
  cv::ellipse(h.palm, cv::Point(320, 220), cv::Size(32, 38), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  cv::rectangle(h.finger, cv::Rect(316, 259, 8, 50), cv::Scalar(255), cv::FILLED);
  cv::rectangle(h.sleeve, cv::Rect(353, 150, 90, 60), cv::Scalar(255), cv::FILLED);
  h.finger &= ~h.palm;
  h.bgr.setTo(kSkin, h.palm | h.finger | h.sleeve);
  h.depth.setTo(0.86, h.sleeve);
  h.depth.setTo(0.8, h.palm);
  h.depth.setTo(0.75, h.finger);
  return h;
}

TEST(VisionHandParts, AFingerSplitFromThePalmByItsDepthJumpIsTheHands) {
  const Hand h = hand_with_finger();
  const vision::GestureDetector det(options());
  const vision::HandObservation o = det.observe(h.bgr, h.depth, camera());
  ASSERT_TRUE(o.found);
  // the finger, all but the pixels at its depth jumps (its outline against the wall)
  EXPECT_GE(count(o.mask & h.finger), 0.9 * count(h.finger));
  EXPECT_GE(count(o.mask & h.palm), 0.95 * count(h.palm));
  // the sleeve, a part larger than a finger at the hand's depth beside it, is not the hand's
  // (the few pixels the hand's 7x7 growth reaches aside)
  EXPECT_LT(count(o.mask & h.sleeve), 0.05 * count(h.sleeve));
}

// a hand seen edge on (a palm held up at the camera's height) 0.8 m away: a band 8 pixels
// tall and 130 long whose depth steps 4 cm every 44 pixels (its surface seen at a grazing
// angle), so the depth-jump cut splits it into three pieces, each under a hand's least area
// (469 pixels at 0.8 m)
struct Band {
  cv::Mat bgr, depth, pieces[3];
};
Band edge_on_band(float step) {
  const cv::Size size(640, 480);
  Band b;
  b.bgr = cv::Mat(size, CV_8UC3, cv::Scalar(128, 128, 128));
  b.depth = cv::Mat(size, CV_32FC1, cv::Scalar(2.0));
  for (int i = 0; i < 3; ++i) {
    b.pieces[i] = cv::Mat::zeros(size, CV_8UC1);
    cv::rectangle(b.pieces[i], cv::Rect(255 + 44 * i, 236, 44, 8), cv::Scalar(255), cv::FILLED);
    b.bgr.setTo(kSkin, b.pieces[i]);
    b.depth.setTo(0.8 + step * static_cast<float>(i - 1), b.pieces[i]);
  }
  return b;
}

TEST(VisionHandParts, AHandSplitIntoPiecesByItsOwnDepthJumpsIsOneCandidate) {
  const Band b = edge_on_band(0.04f);
  const vision::GestureDetector det(options());
  const std::vector<vision::HandObservation> cands = det.observe_candidates(b.bgr, b.depth, camera());
  ASSERT_EQ(cands.size(), 1u);
  // each piece, but for the rows and columns its depth jumps cut (its outline)
  for (const cv::Mat& piece : b.pieces) {
    ASSERT_LT(count(piece), 469);
    EXPECT_GE(count(cands.front().mask & piece), 0.6 * count(piece));
  }
}

// issue 15, the eleventh pass: the sensor loses a share of the pixels at a depth edge
// (camera.sensor.edge_dropout, 0.3), and a palm seen edge on in front of the user's body is
// nearly all edge. A pixel without depth is no depth jump: it is not skin, but it no longer
// cuts the 3x3 pixels round it. When it did, the band with a third of its pixels lost fell
// apart into crumbs of a few pixels each, and there was no candidate (docs/vision.md, "The
// detector", step 2)
TEST(VisionHandParts, ABandWhoseDepthTheSensorLostInPlacesIsStillACandidate) {
  Band b = edge_on_band(0.0f);
  cv::Mat band = b.pieces[0] | b.pieces[1] | b.pieces[2];
  std::mt19937 rng(15);
  int lost = 0;
  for (int r = 0; r < band.rows; ++r)
    for (int c = 0; c < band.cols; ++c)
      if (band.at<uchar>(r, c) && rng() % 10 < 3) {
        b.depth.at<float>(r, c) = 0.0f;
        ++lost;
      }
  ASSERT_GT(lost, count(band) / 4);
  const vision::GestureDetector det(options());
  const std::vector<vision::HandObservation> cands = det.observe_candidates(b.bgr, b.depth, camera());
  ASSERT_EQ(cands.size(), 1u);
  // the band's pixels with depth, but for its outline against the wall
  EXPECT_GE(count(cands.front().mask & band), 0.5 * (count(band) - lost));
  EXPECT_EQ(count(cands.front().mask & ~band), 0);
}

TEST(VisionHandParts, PiecesFarApartInDepthAreNotOneHand) {
  // the same band, its depth stepping 15 cm: three things at three depths, none a hand's
  // size. Each may be a small candidate alone (a palm seen edge and end on shows that
  // little), but no candidate is two of them
  const Band b = edge_on_band(0.15f);
  const vision::GestureDetector det(options());
  const std::vector<vision::HandObservation> cands = det.observe_candidates(b.bgr, b.depth, camera());
  EXPECT_EQ(cands.size(), 2u) << "the pieces at 0.8 and 0.95 m, alone";
  for (const vision::HandObservation& o : cands) {
    int pieces = 0;
    for (const cv::Mat& piece : b.pieces) pieces += count(o.mask & piece) > 0;
    EXPECT_EQ(pieces, 1);
  }
  // the nearest piece (0.65 m) is under half a hand's least area there: no candidate
  for (const vision::HandObservation& o : cands) EXPECT_EQ(count(o.mask & b.pieces[0]), 0);
}

}  // namespace
