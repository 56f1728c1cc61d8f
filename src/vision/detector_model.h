// What the detector's two halves share (gesture_detector.cpp: segmentation, features and
// detection; gesture_model.cpp: the classifier, its training and its file): the feature
// layout, the model file's tag and version, the class names and the forest. Not installed;
// only src/vision/ and its tests include it.
#pragma once

#include <opencv2/ml.hpp>
#include <algorithm>
#include <vector>

#include "vision/gesture_detector.h"

namespace vision::detail {

inline constexpr const char* kNames[kGestures] = {"pointing", "give_me",  "grasp",
                                                  "release",  "thumb_up", "thumb_down"};
// the model file's tag and the features' version: a model of other features is refused
inline constexpr const char* kModelTag = "pilsim_gesture_detector";
inline constexpr int kFeatureVersion = 3;

// the feature grid: kGrid x kGrid cells over a square of kWindow metres across the line of
// sight, centred on the hand, world up at the top; then kGlobal shape values
inline constexpr int kGrid = 12;
inline constexpr double kWindow = 0.30;
inline constexpr int kRays = 16;  // the reach of the hand from the palm's core, in directions
inline constexpr int kGlobal = 16 + kRays + 3;
inline constexpr int kFeatures = 2 * kGrid * kGrid + kGlobal;

// the forest's size
inline constexpr int kTrees = 150;
inline constexpr int kMaxDepth = 20;
inline constexpr int kNotAHand = GestureDetector::kNotAHand;

// `view` becomes the top left `size` (within `frame`) of `buf`, which is made the frame's size
// the first time: images of boxes of any size, one after the other, allocate nothing after
inline void view_of(cv::Mat& buf, cv::Mat& view, cv::Size size, cv::Size frame, int type) {
  if (buf.type() != type || buf.rows < size.height || buf.cols < size.width)
    buf.create(std::max(frame.height, size.height), std::max(frame.width, size.width), type);
  view = buf(cv::Rect(0, 0, size.width, size.height));
}

// Skin (pixel_steps.cpp): 255 where a pixel's colour is skin (in OpenCV's 8-bit HSV: hue 0-28
// or 168-180, saturation 24-178, value at least 12) and its depth (m) lies in [1e-3,
// max_depth], else 0; what cv::cvtColor to HSV and cv::inRange give, read from a table of
// every colour that they made once. `out`: CV_8UC1, allocated, of bgr's size.
void skin_of(const cv::Mat& bgr, const cv::Mat& depth, double max_depth, cv::Mat& out);

// the depth-jump cut: a pixel is cut off its neighbours where the depth varies by more than
// this over the 3x3 pixels around it (an object's outline)
inline constexpr float kDepthJump = 0.03f;

// The depth-jump cut (pixel_steps.cpp) at every `step`-th pixel of every `step`-th row of
// `area` of z (CV_32FC1, m): 255 where the depth's max - min over the 3x3 pixels around
// (those within the image) is at most kDepthJump, else 0; what cv::dilate - cv::erode with a
// 3x3 kernel, compared with kDepthJump, gives at those pixels. `out`: CV_8UC1, allocated, of
// the sampled size. `lo`, `hi`: scratch for one row. The 3x3 min and max are taken as three
// rows' then three columns', so only the pixels asked for are looked at: the hand's box at
// full resolution, or the frame at half.
void depth_cut(const cv::Mat& z, cv::Rect area, int step, cv::Mat& out, std::vector<float>& lo,
               std::vector<float>& hi);

// every `step`-th pixel of every `step`-th row of src, into dst (nearest sampling: no colour
// or depth is blended across an edge; pixel (i, j) of dst is pixel (step i, step j) of src)
template <typename T>
void sample_every(const cv::Mat& src, int step, cv::Mat& dst) {
  dst.create((src.rows + step - 1) / step, (src.cols + step - 1) / step, src.type());
  for (int r = 0; r < dst.rows; ++r) {
    const T* in = src.ptr<T>(r * step);
    T* out = dst.ptr<T>(r);
    for (int c = 0; c < dst.cols; ++c) out[c] = in[c * step];
  }
}

// the hand's frame: at its centroid, the line of sight and world up across it
struct Frame3 {
  Eigen::Vector3d c;      // the hand's centroid
  Eigen::Vector3d v;      // line of sight (camera to hand)
  Eigen::Vector3d up;     // world up across the line of sight
  Eigen::Vector3d right;  // v x up
};
Frame3 view_frame(const Eigen::Vector3d& c, const PinholeCamera& cam);
// principal axes of points (columns by decreasing variance) and their standard deviations
void pca(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& mean,
         Eigen::Matrix3d& axes, Eigen::Vector3d& sd);
// keeps the hand of a blob the forearm is joined to (hand_shape.cpp), in the points and mask
void cut_at_wrist(HandObservation& obs, const cv::Mat& z, const PinholeCamera& cam);
// obs.features from the hand's points and mask; z: the depth (m); z_ref: the depth its
// metric area is taken at (contours, hull, outline: scratch; dt: a view large enough for the
// box grown by 2 pixels, which the distance transform writes into)
void hand_features(HandObservation& obs, const cv::Mat& z, const PinholeCamera& cam,
                   double z_ref, const DetectorOptions& opt,
                   std::vector<std::vector<cv::Point>>& contours, std::vector<cv::Point>& hull,
                   cv::Mat& outline, cv::Mat& dt);

}  // namespace vision::detail

namespace vision {

struct GestureDetector::Model {
  cv::Ptr<cv::ml::RTrees> trees;
};

}  // namespace vision
