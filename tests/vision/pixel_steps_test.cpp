// The detector's per-pixel steps (src/vision/pixel_steps.cpp, docs/vision.md "The detector",
// step 1) give at each pixel asked for what the whole-frame OpenCV operations they replace
// give: skin, cv::cvtColor to HSV and cv::inRange of the colour and of the depth; the
// depth-jump cut, a 3x3 cv::dilate less a 3x3 cv::erode (of the pixels with depth) compared
// with 3 cm; the sampled depth, an INTER_NEAREST halving.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <limits>
#include <random>

#include "vision/detector_model.h"

namespace {

using vision::detail::kDepthJump;
using vision::detail::PixelSteps;
using vision::detail::skin_and_cut;

constexpr double kMaxDepth = 1.5;

// skin as the detector's colour and depth ranges say, over the whole image
cv::Mat reference_skin(const cv::Mat& bgr, const cv::Mat& z) {
  cv::Mat hsv, a, b, depth_ok;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, cv::Scalar(0, 24, 12), cv::Scalar(28, 178, 255), a);
  cv::inRange(hsv, cv::Scalar(168, 24, 12), cv::Scalar(180, 178, 255), b);
  cv::bitwise_or(a, b, a);
  cv::inRange(hsv, cv::Scalar(0, 0, 245), cv::Scalar(180, 23, 255), b);  // clipped near white
  cv::bitwise_or(a, b, a);
  cv::inRange(z, 1e-3, kMaxDepth, depth_ok);
  cv::bitwise_and(a, depth_ok, a);
  return a;
}

// not at a depth jump, over the whole image: the pixels without depth (under 1 mm) are left
// out of the min (they cannot raise the max)
cv::Mat reference_smooth(const cv::Mat& z) {
  cv::Mat hi, lo, smooth, none, z_or_far = z.clone();
  cv::compare(z, 1e-3, none, cv::CMP_LT);
  z_or_far.setTo(std::numeric_limits<float>::max(), none);
  cv::dilate(z, hi, cv::Mat::ones(3, 3, CV_8U));
  cv::erode(z_or_far, lo, cv::Mat::ones(3, 3, CV_8U));
  cv::subtract(hi, lo, hi);
  cv::compare(hi, 0.03, smooth, cv::CMP_LE);
  return smooth;
}

// a frame of skin-coloured and other plates at different depths (jumps at their outlines),
// sensor-like noise, pixels without depth (0), beyond the range, and steps of exactly 3 cm
void plates(cv::Size size, unsigned seed, cv::Mat& bgr, cv::Mat& z) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> depth(0.4f, 1.7f), noise(-0.004f, 0.004f);
  z.create(size, CV_32FC1);
  z.setTo(1.2);
  bgr.create(size, CV_8UC3);
  bgr.setTo(cv::Scalar(90, 120, 200));  // a skin tone
  for (int k = 0; k < 12; ++k) {
    std::uniform_int_distribution<int> x(-5, size.width), y(-5, size.height),
        s(2, std::clamp(size.width / 3, 3, 25)), c(0, 255);
    const cv::Rect r(x(rng), y(rng), s(rng), s(rng));
    cv::rectangle(z, r, cv::Scalar(depth(rng)), cv::FILLED);
    cv::rectangle(bgr, r, cv::Scalar(c(rng), c(rng), c(rng)), cv::FILLED);
  }
  for (int r = 0; r < size.height; ++r)
    for (int c = 0; c < size.width; ++c) {
      float& v = z.at<float>(r, c);
      if (rng() % 50 == 0) v = 0;  // no return
      else if (rng() % 40 == 0) v += (rng() % 2 ? 1 : -1) * kDepthJump;
      else v += noise(rng);
    }
}

TEST(VisionPixelSteps, SkinCutAndDepthMatchOpenCvOverTheFrameAtHalfAndInBoxesAtFull) {
  for (const cv::Size size : {cv::Size(640, 480), cv::Size(37, 23), cv::Size(8, 5)}) {
    cv::Mat bgr, z;
    plates(size, static_cast<unsigned>(size.area()), bgr, z);
    const cv::Mat skin = reference_skin(bgr, z), smooth = reference_smooth(z);
    cv::Mat cut;
    cv::bitwise_and(skin, smooth, cut);
    // the test frames have skin, cut skin and skin left whole
    EXPECT_GT(cv::countNonZero(cut), 0) << size;
    EXPECT_GT(cv::countNonZero(skin & ~smooth), 0) << size;
    EXPECT_GT(cv::countNonZero(~skin), 0) << size;
    PixelSteps steps;
    for (int step : {1, 2, 3}) {
      const cv::Size n((size.width + step - 1) / step, (size.height + step - 1) / step);
      cv::Mat got_cut(n, CV_8UC1), got_skin(n, CV_8UC1), got_z(n, CV_32FC1);
      steps.cut = &got_cut;
      steps.skin = &got_skin;
      steps.z = &got_z;
      skin_and_cut(bgr, z, kMaxDepth, cv::Rect(cv::Point(), size), step, steps);
      for (int i = 0; i < n.height; ++i)
        for (int j = 0; j < n.width; ++j) {
          ASSERT_EQ(got_cut.at<uchar>(i, j), cut.at<uchar>(i * step, j * step))
              << size << " step " << step << " at " << i << "," << j;
          ASSERT_EQ(got_skin.at<uchar>(i, j), skin.at<uchar>(i * step, j * step));
          ASSERT_EQ(got_z.at<float>(i, j), z.at<float>(i * step, j * step));
        }
    }
    // boxes at the frame's corners and edges and inside it, at full resolution
    const int w = size.width, h = size.height;
    for (const cv::Rect box :
         {cv::Rect(0, 0, w / 2 + 1, h / 3 + 1), cv::Rect(w / 3, h / 4, w / 3, h / 2),
          cv::Rect(w - w / 4 - 1, h - h / 3 - 1, w / 4 + 1, h / 3 + 1), cv::Rect(0, h / 2, w, 1),
          cv::Rect(w - 1, 0, 1, h)}) {
      cv::Mat got_cut(box.size(), CV_8UC1), got_skin(box.size(), CV_8UC1);
      steps.cut = &got_cut;
      steps.skin = &got_skin;
      steps.z = nullptr;
      skin_and_cut(bgr, z, kMaxDepth, box, 1, steps);
      EXPECT_EQ(cv::countNonZero(got_cut != cut(box)), 0) << size << " box " << box;
      EXPECT_EQ(cv::countNonZero(got_skin != skin(box)), 0) << size << " box " << box;
    }
  }
}

TEST(VisionPixelSteps, EveryColourIsSkinExactlyWhenItsHsvIsInSkinsRanges) {
  // every 24-bit colour once, in a 4096 x 4096 image, its depth in and out of range
  cv::Mat bgr(4096, 4096, CV_8UC3), z(4096, 4096, CV_32FC1);
  for (int i = 0; i < 4096 * 4096; ++i) {
    bgr.ptr<cv::Vec3b>()[i] = cv::Vec3b(uchar(i >> 16), uchar(i >> 8), uchar(i));
    const int k = (i / 4096 / 512) % 5;  // no return, in range, at the range's ends, beyond
    z.ptr<float>()[i] = k == 0 ? 0.f : k == 1 ? 0.9f : k == 2 ? 1.5f : k == 3 ? 1e-3f : 1.6f;
  }
  const cv::Mat want = reference_skin(bgr, z);
  cv::Mat got(bgr.size(), CV_8UC1), cut(bgr.size(), CV_8UC1);
  PixelSteps steps;
  steps.cut = &cut;
  steps.skin = &got;
  skin_and_cut(bgr, z, kMaxDepth, cv::Rect(0, 0, 4096, 4096), 1, steps);
  EXPECT_EQ(cv::countNonZero(got != want), 0);
  // the ranges do select: some colours are skin and most are not
  EXPECT_GT(cv::countNonZero(got), 100000);
  EXPECT_LT(cv::countNonZero(got), 4096 * 4096 / 4);
}

// one pixel's answer, its depth in range
bool skin(const cv::Vec3b& bgr, const PixelSteps* balance = nullptr) {
  const cv::Mat c(1, 1, CV_8UC3, cv::Scalar(bgr[0], bgr[1], bgr[2])), z(1, 1, CV_32FC1, cv::Scalar(0.9));
  cv::Mat cut(1, 1, CV_8UC1), got(1, 1, CV_8UC1);
  PixelSteps steps;
  if (balance) steps = *balance;
  steps.cut = &cut;
  steps.skin = &got;
  skin_and_cut(c, z, kMaxDepth, cv::Rect(0, 0, 1, 1), 1, steps);
  return got.at<uchar>(0, 0) != 0;
}

// issue 15, the sixth pass: a light hand the sensor clipped to near white has lost its colour
// and may be skin (value at least 245 of 255, saturation under 24); a light grey, a white
// below the clip and a saturated white-blue are not
TEST(VisionPixelSteps, AColourClippedToNearWhiteMayBeSkin) {
  EXPECT_TRUE(skin(cv::Vec3b(240, 248, 248)));   // the hand of held-out sample 408 (BGR)
  EXPECT_TRUE(skin(cv::Vec3b(255, 255, 255)));
  EXPECT_FALSE(skin(cv::Vec3b(230, 238, 238)));  // the same, 4 % darker: not clipped
  EXPECT_FALSE(skin(cv::Vec3b(128, 128, 128)));
  EXPECT_FALSE(skin(cv::Vec3b(255, 200, 200)));  // saturated blue-white
}

// issue 15, the sixth pass: the skin test takes the colour white-balanced on the pixels the
// robot knows are its workspace (their depth blanked) and not its own bodies. A light hand
// in a green-blue cast (the workspace's walls grey in it) is out of skin's ranges as seen,
// and in them once the cast is taken out; Robin's orange arm, left out, does not skew it
TEST(VisionPixelSteps, TheWhiteBalanceTakesTheCastOutOfTheWorkspaceGrey) {
  const cv::Size size(160, 120);
  const cv::Vec3b cast_grey(150, 140, 120);  // a grey wall in a cool (green-blue) light, BGR
  const cv::Vec3b hand(150, 150, 155);       // light skin (R > G > B) in that light: grey
  ASSERT_FALSE(skin(hand));
  cv::Mat bgr(size, CV_8UC3, cv::Scalar(cast_grey[0], cast_grey[1], cast_grey[2]));
  cv::Mat z(size, CV_32FC1, cv::Scalar(0.0)), occ(size, CV_32FC1, cv::Scalar(0.0));
  // Robin's arm over a third of the frame, seen (depth) and known (occluders)
  const cv::Rect arm(0, 0, size.width / 3, size.height);
  bgr(arm).setTo(cv::Scalar(0, 90, 230));
  z(arm).setTo(0.0);
  occ(arm).setTo(0.8);
  // the user over another third, with depth
  const cv::Rect user(size.width / 3, 0, size.width / 3, size.height);
  bgr(user).setTo(cv::Scalar(hand[0], hand[1], hand[2]));
  z(user).setTo(0.9);
  PixelSteps steps;
  ASSERT_TRUE(vision::detail::white_balance(bgr, z, occ, steps));
  EXPECT_TRUE(skin(hand, &steps));
  // the wall's grey comes out grey
  const cv::Vec3b g(steps.balance[0][cast_grey[0]], steps.balance[1][cast_grey[1]],
                    steps.balance[2][cast_grey[2]]);
  EXPECT_LE(std::max({g[0], g[1], g[2]}) - std::min({g[0], g[1], g[2]}), 2);
  // without the occluders, the orange arm counts as workspace and the balance is off
  PixelSteps skewed;
  ASSERT_TRUE(vision::detail::white_balance(bgr, z, cv::Mat(), skewed));
  EXPECT_GT(std::abs(int(skewed.balance[2][cast_grey[2]]) - int(g[2])), 10);
  // too little workspace seen (under a tenth of the frame): no balance
  cv::Mat near(size, CV_32FC1, cv::Scalar(0.9));
  near(cv::Rect(0, 0, 10, size.height)).setTo(0.0);
  PixelSteps none;
  EXPECT_FALSE(vision::detail::white_balance(bgr, near, cv::Mat(), none));
  EXPECT_FALSE(none.balanced);
}

}  // namespace
