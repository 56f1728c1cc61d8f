// The detector's per-pixel steps (src/vision/pixel_steps.cpp) give at each pixel asked for
// what the whole-frame OpenCV operations they replace give: the skin test, cv::cvtColor to
// HSV and cv::inRange; the depth-jump cut, a 3x3 cv::dilate less a 3x3 cv::erode compared
// with 3 cm; the half-resolution sampling, an INTER_NEAREST halving.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "vision/detector_model.h"

namespace {

using vision::detail::depth_cut;
using vision::detail::kDepthJump;
using vision::detail::sample_every;
using vision::detail::skin_of;

// a depth image of plates at different depths (jumps at their outlines), sensor-like noise,
// pixels without depth (0) and differences at the threshold itself
cv::Mat plates(cv::Size size, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> depth(0.4f, 1.6f), noise(-0.004f, 0.004f);
  cv::Mat z(size, CV_32FC1, cv::Scalar(1.2));
  for (int k = 0; k < 12; ++k) {
    std::uniform_int_distribution<int> x(-5, size.width), y(-5, size.height), s(2, 25);
    cv::rectangle(z, cv::Rect(x(rng), y(rng), s(rng), s(rng)), cv::Scalar(depth(rng)), cv::FILLED);
  }
  for (int r = 0; r < z.rows; ++r)
    for (int c = 0; c < z.cols; ++c) {
      float& v = z.at<float>(r, c);
      if (rng() % 50 == 0) v = 0;  // no return
      else if (rng() % 40 == 0) v += (rng() % 2 ? 1 : -1) * kDepthJump;  // a step of exactly 3 cm
      else v += noise(rng);
    }
  return z;
}

cv::Mat reference_cut(const cv::Mat& z) {
  cv::Mat hi, lo, cut;
  cv::dilate(z, hi, cv::Mat::ones(3, 3, CV_8U));
  cv::erode(z, lo, cv::Mat::ones(3, 3, CV_8U));
  cv::subtract(hi, lo, hi);
  cv::compare(hi, 0.03, cut, cv::CMP_LE);
  return cut;
}

TEST(VisionDepthCut, MatchesDilateLessErodeOverTheFrameAtHalfAndInBoxesAtFull) {
  for (const cv::Size size : {cv::Size(640, 480), cv::Size(37, 23), cv::Size(8, 5)}) {
    const cv::Mat z = plates(size, static_cast<unsigned>(size.area()));
    const cv::Mat ref = reference_cut(z);
    std::vector<float> lo, hi;
    for (int step : {1, 2, 3}) {
      cv::Mat got((size.height + step - 1) / step, (size.width + step - 1) / step, CV_8UC1);
      depth_cut(z, cv::Rect(cv::Point(), size), step, got, lo, hi);
      for (int i = 0; i < got.rows; ++i)
        for (int j = 0; j < got.cols; ++j)
          ASSERT_EQ(got.at<uchar>(i, j), ref.at<uchar>(i * step, j * step))
              << size << " step " << step << " at " << i << "," << j;
    }
    // boxes at the frame's corners and edges and inside it
    const int w = size.width, h = size.height;
    for (const cv::Rect box : {cv::Rect(0, 0, w / 2 + 1, h / 3 + 1), cv::Rect(w / 3, h / 4, w / 3, h / 2),
                               cv::Rect(w - w / 4 - 1, h - h / 3 - 1, w / 4 + 1, h / 3 + 1),
                               cv::Rect(0, h / 2, w, 1), cv::Rect(w - 1, 0, 1, h)}) {
      cv::Mat got(box.size(), CV_8UC1);
      depth_cut(z, box, 1, got, lo, hi);
      EXPECT_EQ(cv::countNonZero(got != ref(box)), 0) << size << " box " << box;
    }
    // the test images do have both: smooth pixels and cut ones
    EXPECT_GT(cv::countNonZero(ref), 0) << size;
    EXPECT_GT(cv::countNonZero(ref == 0), 0) << size;
  }
}

TEST(VisionSkin, EveryColourIsSkinExactlyWhenItsHsvIsInSkinsRangesAndItsDepthInRange) {
  // every 24-bit colour once, in a 4096 x 4096 image, its depth in and out of range
  cv::Mat bgr(4096, 4096, CV_8UC3), z(4096, 4096, CV_32FC1);
  for (int i = 0; i < 4096 * 4096; ++i) {
    bgr.ptr<cv::Vec3b>()[i] = cv::Vec3b(uchar(i >> 16), uchar(i >> 8), uchar(i));
    const int k = (i * 7919) % 5;  // no return, in range, at the range's ends, beyond
    z.ptr<float>()[i] = k == 0 ? 0.f : k == 1 ? 0.9f : k == 2 ? 1.5f : k == 3 ? 1e-3f : 1.6f;
  }
  cv::Mat hsv, a, b, want, depth_ok;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, cv::Scalar(0, 24, 12), cv::Scalar(28, 178, 255), a);
  cv::inRange(hsv, cv::Scalar(168, 24, 12), cv::Scalar(180, 178, 255), b);
  cv::bitwise_or(a, b, want);
  cv::inRange(z, 1e-3, 1.5, depth_ok);
  cv::bitwise_and(want, depth_ok, want);
  cv::Mat got(bgr.size(), CV_8UC1);
  skin_of(bgr, z, 1.5, got);
  EXPECT_EQ(cv::countNonZero(got != want), 0);
  // the ranges do select: some colours are skin and most are not
  EXPECT_GT(cv::countNonZero(got), 100000);
  EXPECT_LT(cv::countNonZero(got), 4096 * 4096 / 4);
  // a box of a larger image (rows with a stride)
  cv::Mat box(bgr.size() / 4, CV_8UC1);
  const cv::Rect roi(1000, 2000, box.cols, box.rows);
  skin_of(bgr(roi), z(roi), 1.5, box);
  EXPECT_EQ(cv::countNonZero(box != want(roi)), 0);
}

TEST(VisionSampling, SamplingEveryOtherPixelIsANearestHalving) {
  cv::Mat bgr(480, 640, CV_8UC3), z(480, 640, CV_32FC1);
  cv::randu(bgr, 0, 256);
  cv::randu(z, 0.0, 2.0);
  cv::Mat got_bgr, got_z, ref_bgr, ref_z;
  sample_every<cv::Vec3b>(bgr, 2, got_bgr);
  sample_every<float>(z, 2, got_z);
  cv::resize(bgr, ref_bgr, cv::Size(320, 240), 0, 0, cv::INTER_NEAREST);
  cv::resize(z, ref_z, cv::Size(320, 240), 0, 0, cv::INTER_NEAREST);
  EXPECT_EQ(cv::norm(got_bgr, ref_bgr, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(got_z, ref_z, cv::NORM_INF), 0);
  // an odd size: the last row and column sample the frame's last ones (2i, not a rounded scale)
  cv::Mat odd(5, 7, CV_32FC1), half;
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 7; ++c) odd.at<float>(r, c) = static_cast<float>(10 * r + c);
  sample_every<float>(odd, 2, half);
  ASSERT_EQ(half.size(), cv::Size(4, 3));
  EXPECT_EQ(half.at<float>(2, 3), 46.0f);
  EXPECT_EQ(half.at<float>(1, 1), 22.0f);
}

}  // namespace
