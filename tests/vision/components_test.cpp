// The detector's connected parts (src/vision/components.cpp, parts_of) are OpenCV's: the same
// labels, boxes, areas and centroids as cv::connectedComponentsWithStats gives, to the bit,
// for masks of the kinds the detector labels (skin blobs and crumbs, views of larger buffers,
// a mask with no background), at one thread and at OpenCV's default.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <cstring>
#include <random>

#include "vision/detector_model.h"

namespace {

using vision::detail::parts_of;

// blobs (hand-sized ellipses, thin fingers) and single-pixel crumbs on a background
cv::Mat blobs(cv::Size size, unsigned seed) {
  std::mt19937 rng(seed);
  cv::Mat m(size, CV_8UC1, cv::Scalar(0));
  std::uniform_int_distribution<int> x(-10, size.width + 10), y(-10, size.height + 10),
      axis(1, std::max(2, size.width / 4)), angle(0, 179);
  for (int k = 0; k < 8; ++k)
    cv::ellipse(m, {x(rng), y(rng)}, {axis(rng), axis(rng) / 3 + 1}, angle(rng), 0, 360, 255, -1);
  std::uniform_int_distribution<int> px(0, size.width - 1), py(0, size.height - 1);
  for (int k = 0; k < size.area() / 50; ++k) m.at<uchar>(py(rng), px(rng)) = 255;
  for (int k = 0; k < size.area() / 80; ++k) m.at<uchar>(py(rng), px(rng)) = 0;
  return m;
}

bool same_bits(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  for (int r = 0; r < a.rows; ++r)
    if (std::memcmp(a.ptr(r), b.ptr(r), a.cols * a.elemSize()) != 0) return false;
  return true;
}

void expect_as_opencv(const cv::Mat& mask, const std::string& what) {
  cv::Mat l0, s0, c0, l1, s1, c1;
  const int n0 = cv::connectedComponentsWithStats(mask, l0, s0, c0, 8, CV_32S);
  const int n1 = parts_of(mask, l1, s1, c1);
  ASSERT_EQ(n1, n0) << what;
  EXPECT_TRUE(same_bits(l1, l0)) << what << ": labels";
  EXPECT_TRUE(same_bits(s1, s0)) << what << ": stats";
  EXPECT_TRUE(same_bits(c1, c0)) << what << ": centroids";  // NaN for an empty label too
  // the labels alone, as cv::connectedComponents gives them
  cv::Mat l2, l3;
  EXPECT_EQ(parts_of(mask, l2), cv::connectedComponents(mask, l3, 8, CV_32S)) << what;
  EXPECT_TRUE(same_bits(l2, l3)) << what << ": labels alone";
}

TEST(VisionComponents, PartsAreOpenCVsLabelsStatsAndCentroids) {
  const int threads = cv::getNumThreads();
  for (int t : {1, threads}) {
    cv::setNumThreads(t);
    for (unsigned seed = 1; seed <= 12; ++seed)
      for (cv::Size size : {cv::Size(320, 240), cv::Size(251, 263), cv::Size(37, 5)})
        expect_as_opencv(blobs(size, seed), "seed " + std::to_string(seed) + " " +
                                                std::to_string(size.width) + "x" +
                                                std::to_string(size.height));
  }
  cv::setNumThreads(threads);
}

TEST(VisionComponents, AViewOfALargerBufferIsLabelledAsItself) {
  // the detector labels its box as the top left of a frame-sized buffer whose other pixels
  // hold an earlier candidate's
  const cv::Mat buffer = blobs(cv::Size(640, 480), 7);
  const cv::Mat view = buffer(cv::Rect(0, 0, 213, 171));
  expect_as_opencv(view, "view");
  cv::Mat l, s, c;
  const int n = parts_of(view, l, s, c);
  int area = 0;
  for (int k = 1; k < n; ++k) area += s.at<int>(k, cv::CC_STAT_AREA);
  EXPECT_EQ(area, cv::countNonZero(view)) << "only the view's pixels are counted";
}

TEST(VisionComponents, AMaskWithoutBackgroundOrWithoutPartsIsAsOpenCVs) {
  expect_as_opencv(cv::Mat(7, 9, CV_8UC1, cv::Scalar(255)), "all set");
  expect_as_opencv(cv::Mat(7, 9, CV_8UC1, cv::Scalar(0)), "none set");
  cv::Mat l, s, c;
  EXPECT_EQ(parts_of(cv::Mat(7, 9, CV_8UC1, cv::Scalar(255)), l, s, c), 2);
  EXPECT_EQ(s.at<int>(1, cv::CC_STAT_AREA), 63);
  EXPECT_DOUBLE_EQ(c.at<double>(1, 0), 4.0);
}

}  // namespace
