// The flat forest the classifier votes with (src/vision/forest.cpp) counts the votes that
// cv::ml::RTrees::getVotes counts, tree by tree, for the shipped model: on samples whose
// features lie at, just below and just above the thresholds its splits use (a split sends a
// value equal to its threshold left), and on all-zero and extreme samples.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "vision/detector_model.h"

namespace {

using vision::detail::FlatForest;
using vision::detail::kFeatures;

cv::Ptr<cv::ml::RTrees> shipped() {
  cv::FileStorage fs(std::string(PILSIM_SOURCE_DIR) + "/assets/models/gesture_detector.yml.gz",
                     cv::FileStorage::READ);
  auto trees = cv::ml::RTrees::create();
  trees->read(fs["classifier"]);
  return trees;
}

// OpenCV's votes for x, in the order of its class labels
std::vector<int> opencv_votes(const cv::ml::RTrees& trees, const std::vector<float>& x,
                              std::vector<int>* labels = nullptr) {
  cv::Mat sample(1, kFeatures, CV_32F, const_cast<float*>(x.data())), v;
  trees.getVotes(sample, v, 0);
  if (labels) labels->assign(v.ptr<int>(0), v.ptr<int>(0) + v.cols);
  return std::vector<int>(v.ptr<int>(1), v.ptr<int>(1) + v.cols);
}

TEST(VisionForest, TheFlatForestVotesAsOpenCVsTreesAtTheirThresholds) {
  const cv::Ptr<cv::ml::RTrees> trees = shipped();
  ASSERT_TRUE(trees->isTrained());
  const FlatForest flat = FlatForest::of(*trees);
  ASSERT_FALSE(flat.empty());
  EXPECT_EQ(flat.roots.size(), static_cast<std::size_t>(vision::detail::kTrees));
  std::vector<int> labels;
  opencv_votes(*trees, std::vector<float>(kFeatures, 0.0f), &labels);
  EXPECT_EQ(flat.labels, labels);
  // each feature's thresholds, as the splits hold them
  std::vector<std::vector<float>> at(kFeatures);
  for (const auto& s : trees->getSplits()) at[static_cast<std::size_t>(s.varIdx)].push_back(s.c);
  std::mt19937 rng(15);
  int differing_leaves = 0;
  std::vector<int> first;
  for (int i = 0; i < 400; ++i) {
    std::vector<float> x(kFeatures, 0.0f);
    for (int k = 0; k < kFeatures; ++k) {
      const auto& t = at[static_cast<std::size_t>(k)];
      if (t.empty()) continue;
      const float c = t[rng() % t.size()];
      switch (rng() % 3) {  // at the threshold, or the next float either side of it
        case 0: x[static_cast<std::size_t>(k)] = c; break;
        case 1: x[static_cast<std::size_t>(k)] = std::nextafter(c, -std::numeric_limits<float>::max()); break;
        default: x[static_cast<std::size_t>(k)] = std::nextafter(c, std::numeric_limits<float>::max());
      }
    }
    std::vector<int> got;
    ASSERT_TRUE(flat.vote(x.data(), got));
    ASSERT_EQ(got, opencv_votes(*trees, x)) << "sample " << i;
    if (i == 0) first = got;
    else differing_leaves += got != first;
  }
  // the samples reach different leaves: the votes differ from sample to sample
  EXPECT_GT(differing_leaves, 300);
  for (const float v : {0.0f, -1e30f, 1e30f}) {
    const std::vector<float> x(kFeatures, v);
    std::vector<int> got;
    ASSERT_TRUE(flat.vote(x.data(), got));
    EXPECT_EQ(got, opencv_votes(*trees, x)) << v;
  }
}

TEST(VisionForest, ASampleWithAValueOpenCVTakesAsMissingIsLeftToOpenCV) {
  const cv::Ptr<cv::ml::RTrees> trees = shipped();
  const FlatForest flat = FlatForest::of(*trees);
  std::vector<float> x(kFeatures, 0.0f);
  x[17] = std::numeric_limits<float>::max();  // cv::ml::TrainData::missingValue()
  ASSERT_EQ(x[17], cv::ml::TrainData::missingValue());
  std::vector<int> got{-7};
  EXPECT_FALSE(flat.vote(x.data(), got));
  EXPECT_EQ(got, std::vector<int>{-7}) << "left untouched";
}

TEST(VisionForest, AnUntrainedForestIsNotFlattened) {
  EXPECT_TRUE(FlatForest::of(*cv::ml::RTrees::create()).empty());
}

}  // namespace
