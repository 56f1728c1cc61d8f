// What the detector's two halves share (gesture_detector.cpp: segmentation, features and
// detection; gesture_model.cpp: the classifier, its training and its file): the feature
// layout, the model file's tag and version, the class names and the forest. Not installed;
// only src/vision/ includes it.
#pragma once

#include <opencv2/ml.hpp>

#include "vision/gesture_detector.h"

namespace vision::detail {

inline constexpr const char* kNames[kGestures] = {"pointing", "give_me",  "grasp",
                                                  "release",  "thumb_up", "thumb_down"};
// the model file's tag and the features' version: a model of other features is refused
inline constexpr const char* kModelTag = "pilsim_gesture_detector";
inline constexpr int kFeatureVersion = 2;

// the feature grid: kGrid x kGrid cells over a square of kWindow metres across the line of
// sight, centred on the hand, world up at the top; then kGlobal shape values
inline constexpr int kGrid = 12;
inline constexpr double kWindow = 0.30;
inline constexpr int kGlobal = 16;
inline constexpr int kFeatures = 2 * kGrid * kGrid + kGlobal;

// the forest's size
inline constexpr int kTrees = 100;

}  // namespace vision::detail

namespace vision {

struct GestureDetector::Model {
  cv::Ptr<cv::ml::RTrees> trees;
};

}  // namespace vision
