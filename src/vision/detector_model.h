// What the detector's parts share (gesture_detector.cpp: candidates, segmentation and
// detection; pixel_steps.cpp: the skin test and the depth-jump cut; occluders.cpp: the hand
// joined and completed across what the robot knows hides it; hand_shape.cpp: the wrist cut and
// the features; gesture_model.cpp: the classifier, its training and its file; geometry.cpp:
// the names, the camera and the plane cut; components.cpp: connected parts; forest.cpp: the
// forest flattened for voting): the feature layout, the model file's tag and
// version, the class names and the forest. Not installed; only src/vision/, its tests and
// bench/vision_bench.cpp include it.
#pragma once

#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>
#include <algorithm>
#include <array>
#include <optional>
#include <vector>

#include "vision/gesture_detector.h"

namespace vision::detail {

inline constexpr const char* kNames[kGestures] = {"pointing", "give_me",  "grasp",
                                                  "release",  "thumb_up", "thumb_down"};
// the model file's tag and the features' version: a model of other features is refused
inline constexpr const char* kModelTag = "pilsim_gesture_detector";
inline constexpr int kFeatureVersion = 4;

// the feature grid: kGrid x kGrid cells over a square of kWindow metres across the line of
// sight, centred on the hand, world up at the top; then kGlobal shape values
inline constexpr int kGrid = 12;
inline constexpr double kWindow = 0.30;
inline constexpr int kRays = 16;  // the reach of the hand from the palm's core, in directions
inline constexpr int kGlobal = 16 + kRays + 3 + 4;
inline constexpr int kFeatures = 2 * kGrid * kGrid + kGlobal;

// the forest's size
inline constexpr int kTrees = 150;
inline constexpr int kMaxDepth = 20;
// the features each split draws from: 30 of the 327, not OpenCV's default (the square root,
// 18): about 15 more of the 7200 frames of seeds 8 to 10 read, over three forest seeds
// (docs/vision.md, the twelfth pass)
inline constexpr int kActiveVars = 30;
inline constexpr int kNotAHand = GestureDetector::kNotAHand;

// `view` becomes the top left `size` (within `frame`) of `buf`, which is made the frame's size
// the first time: images of boxes of any size, one after the other, allocate nothing after
inline void view_of(cv::Mat& buf, cv::Mat& view, cv::Size size, cv::Size frame, int type) {
  if (buf.type() != type || buf.rows < size.height || buf.cols < size.width)
    buf.create(std::max(frame.height, size.height), std::max(frame.width, size.width), type);
  view = buf(cv::Rect(0, 0, size.width, size.height));
}

// r grown by `pad` pixels on each side, within an image of `size`
inline cv::Rect grown_rect(const cv::Rect& r, int pad, cv::Size size) {
  return cv::Rect(r.x - pad, r.y - pad, r.width + 2 * pad, r.height + 2 * pad) &
         cv::Rect(0, 0, size.width, size.height);
}

// the depth-jump cut: a pixel is cut off its neighbours where the depth varies by more than
// this over the 3x3 pixels around it (an object's outline)
inline constexpr float kDepthJump = 0.03f;

// Where skin_and_cut() writes, each CV_8UC1 (CV_32FC1 for z) of the sampled size, allocated
// by the caller: `cut`, and `skin` and `z` unless null; `lo` and `hi` are its scratch.
struct PixelSteps {
  cv::Mat* cut = nullptr;
  cv::Mat* skin = nullptr;
  cv::Mat* z = nullptr;
  std::vector<float> lo, hi;
  // the frame's white balance (white_balance()): each channel's value as the skin test takes
  // it (B, G, R), unless `balanced` is false
  bool balanced = false;
  std::array<std::array<uchar, 256>, 3> balance{};
};

// The frame's white balance, as a camera's grey-world balance would set it, from what the
// robot knows is its workspace: the pixels whose depth was blanked (0: the walls, the floor
// and the table, seen where the empty workspace was; and pixels without depth) and that no
// known occluder (`occ`, metres, or empty; Robin's own bodies) covers. Their mean colour is
// taken to be grey: each channel is scaled by the mean of the three means over its own (at
// most 2x either way). Left unbalanced (false) when under a tenth of the frame is such.
bool white_balance(const cv::Mat& bgr, const cv::Mat& z, const cv::Mat& occ, PixelSteps& out);

// The detector's step 1 (pixel_steps.cpp) at every `step`-th pixel of every `step`-th row of
// `area`, in one pass: `skin`, 255 where the pixel's colour is skin (in OpenCV's 8-bit HSV:
// hue 0-28 or 168-180, saturation 24-178, value at least 12; or clipped to near white, any
// hue, saturation under 24, value at least 245) and its depth (z, CV_32FC1, m)
// lies in [1e-3, max_depth]; `cut`, 255 where it is skin and not at a depth jump (the depth's
// max - min over the 3x3 pixels around, those within the image and with a depth of at least
// 1e-3, is at most kDepthJump); `z`,
// the depth sampled. What cv::cvtColor to HSV with cv::inRange, and a 3x3 cv::dilate less
// cv::erode compared with kDepthJump, give at those pixels: the colour is converted as
// cv::cvtColor converts it, only the pixels asked for are looked at (the hand's box at full
// resolution, or the frame at half), and the depth's min and max only round skin pixels.
// The colour is white-balanced first where `out.balanced`.
void skin_and_cut(const cv::Mat& bgr, const cv::Mat& z, double max_depth, cv::Rect area,
                  int step, PixelSteps& out);

// components.cpp: the 8-connected parts of a CV_8UC1 mask, the background 0: the labels
// (CV_32SC1), stats (CV_32SC1, n x 5) and centroids (CV_64FC1, n x 2) that
// cv::connectedComponentsWithStats gives, the same to the bit, in a fraction of its time.
// Returns n, the number of labels.
int parts_of(const cv::Mat& mask, cv::Mat& labels, cv::Mat& stats, cv::Mat& centroids);
// the labels alone (cv::connectedComponents' labels)
int parts_of(const cv::Mat& mask, cv::Mat& labels);

// hand_parts.cpp: dilates src (a view of a larger buffer) into dst within the view: OpenCV's
// filters otherwise read the buffer's pixels round a view, which hold an earlier candidate's
void dilate_in(const cv::Mat& src, cv::Mat& dst, const cv::Mat& kernel);
// adds to seed (CV_8UC1, 255 on the part `blob`) the other parts (labels and stats of
// parts_of) of at most max_pixels pixels that `grown` (the blob
// grown) touches: a finger held out in front of the palm, split from it by the depth jump
// where it leaves the palm. touched: scratch. False when there is none.
bool add_fingers(const cv::Mat& labels, const cv::Mat& stats, int blob, const cv::Mat& grown,
                 double max_pixels, cv::Mat& seed, std::vector<int>& touched);
// adds to seed (CV_8UC1) every part (labels of parts_of) with votes[label] > 0:
// the full-resolution parts of a candidate joined from pieces (join_split_pieces)
void add_voted(const cv::Mat& labels, const std::vector<int>& votes, cv::Mat& seed);

// a known occluder hides a hand when it lies at least this much nearer than the hand (m): the
// robot knows its occluders' depths exactly, and a hand's median depth is noisy by a few
// millimetres (2.4 mm at 1.2 m); 2 cm before 24 December, when a hand just behind the leg
// Robin holds (2 cm in radius) was not hidden by it
inline constexpr double kInFront = 0.01;

// occluders.cpp: bridge (CV_8UC1, the box's size) := 255 at the pixels of `roi` where a known
// occluder (occ, its depth in metres, 0 elsewhere) lies kInFront or more in front of a hand at
// depth z_hand, and at the rest of each connected part of it that lies less than kInFront
// behind the hand (a round leg's outline, at its axis's depth), grown by 2 pixels (the depth
// cut's margin round what was blanked from the depth); false where none lies in front
bool hidden_in_front(const cv::Mat& occ, cv::Rect roi, double z_hand, cv::Mat& bridge);
// the box of part l in the stats of parts_of
inline cv::Rect part_box(const cv::Mat& stats, int l) {
  return {stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP),
          stats.at<int>(l, cv::CC_STAT_WIDTH), stats.at<int>(l, cv::CC_STAT_HEIGHT)};
}
// part_joins.cpp: a union of the half-resolution parts (labels of
// parts_of) that are one hand
struct PartUnion {
  std::vector<int> root;      // by label: the part it is joined to (itself when none)
  std::vector<cv::Rect> box;  // by root: the box of the parts joined to it
  int joined = 0;             // how many parts were joined into others
  void reset(const cv::Mat& stats, int n);  // n parts, each alone
  int find(int l) const;                    // the root of part l
  cv::Rect united(int ra, int rb) const {   // the box the roots ra and rb would have
    return box[static_cast<std::size_t>(ra)] | box[static_cast<std::size_t>(rb)];
  }
  void join(int ra, int rb);  // the roots ra and rb made one (the smaller label the root)
  // the joined parts' labels rewritten to their root's, their areas summed, their boxes and
  // centroids merged (a joined part's area is 0 after); flag[root] := 1 for each root joined to
  void apply(cv::Mat& labels, cv::Mat& stats, cv::Mat& centroids, std::vector<uchar>& flag) const;
};

// the least metric area of a hand candidate (m^2)
inline constexpr double kLeastHand = 0.0012;
// a hand lies within this extent (m): its length and a little
inline constexpr double kHandExtent = 0.24;
// a piece of a hand split by its depth jumps: at least this many half-resolution pixels, within
// this many of another piece, its pixel there this near in depth to the other's (m), and the two
// pieces' median depths within a hand's window (m)
inline constexpr int kLeastPiece = 8;
inline constexpr int kPieceGap = 3;
inline constexpr double kPieceDepth = 0.10;
inline constexpr double kPieceSpread = 0.12;
struct SplitScratch {
  std::vector<float> piece_z, zs;
  PartUnion parts;
};
// part_joins.cpp: a hand seen edge on (a palm held up, seen from the height of the hand) is a
// thin band whose depth changes fast across it, and the depth-jump cut splits it into pieces
// each smaller than a hand. The parts (labels, stats and centroids of
// parts_of at 1/step of the resolution, n labels, z their depth) of
// kLeastPiece pixels or more and of less than kLeastHand's metric area, with pixels within
// kPieceGap of each other and kPieceDepth of each other's depth, within kPieceSpread of each
// other's median depth and together within kHandExtent
// (at fx, fy), are made one part (PartUnion::apply). split[l] := 1 for the parts so joined.
// Returns how many parts were joined into others.
int join_split_pieces(const cv::Mat& z, int step, double fx, double fy, cv::Mat& labels,
                      cv::Mat& stats, cv::Mat& centroids, int n, std::vector<uchar>& split,
                      SplitScratch& ss);

// js: its images, kept from frame to frame (a frame of the same size allocates none)
struct JoinScratch {
  cv::Mat occ, seen, grown, labels;
  PartUnion parts;
  const cv::Mat k5 = cv::Mat::ones(5, 5, CV_8U);
};
// occluders.cpp: the candidates' half-resolution skin parts (labels, stats and centroids of
// parts_of, n labels, z their depth) that touch the same known
// occluder (occ, full resolution, sampled every `step`) kInFront or more nearer than their
// median depth where they touch it (its nearest depth within 4 pixels of theirs),
// within 12 cm of each other's median depth and together within a hand's extent (0.3 m at
// fx), are made one part: the labels of the others rewritten to the smallest, their areas
// summed, boxes and centroids merged. A hand seen in pieces either side of the leg Robin holds
// is then one candidate of a hand's area. hidden[l] := 1 for the parts (by label, after the
// joining) partly hidden: they touch an occluder kInFront or more in front of them. Returns
// how many parts were joined into others.
int join_across_occluders(const cv::Mat& occ, int step, double fx, const cv::Mat& z,
                          cv::Mat& labels, cv::Mat& stats, cv::Mat& centroids, int n,
                          std::vector<uchar>& hidden, JoinScratch& js);
// Completes the hand where a known occluder hides it: along each column, then each row, a run
// of pixels that are not the hand's (0 in `mask`), each hidden (255 in `hidden`) or without
// depth, at least one hidden, with the hand's pixels at both ends, is the hand's, at the depth
// linearly interpolated between the two ends (from z into zf; a row's overrides a column's).
// mask, hidden, z and zf: views of the box; hidden is marked 128 where completed. Returns how
// many pixels were added to `mask`.
int complete_hidden(cv::Mat& mask, cv::Mat& hidden, const cv::Mat& z, cv::Mat& zf);

// geometry.cpp: how far ahead of the camera a pixel lies along the floor, towards where the
// user stands (the horizontal line from the camera to the user's face, which the robot
// knows): the chest is about as far as the face, a hand is held in front of it
struct Toward {
  bool known = false;
  double face = 0;  // the face's distance ahead
  double gx = 0, gy = 0, gz = 1;  // the direction in the camera frame
  double fx = 1, fy = 1, cx = 0, cy = 0;
  double ahead(double u, double v, double z) const {
    return z * (gx * (u - cx) / fx + gy * (v - cy) / fy + gz);
  }
};
// the camera's direction towards the user's face (options.face_W); not known without it, or
// when the face is within 0.2 m of the camera along the floor
Toward toward_user(const PinholeCamera& cam, const DetectorOptions& opt);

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
// the pointing finger's ray (pointing_ray.cpp): its tip is the farthest of the hand's points
// from the palm's core (`core`) that ends a thin protrusion (not a forearm kept with the
// hand), in one of 16 directions across the line of sight (f); the line to it refitted to the
// points near it beyond the knuckles; the origin moved from the seen surface towards the
// finger's axis (camera_W: the camera's centre). nullopt: nothing reaches beyond the
// knuckles, or too few points lie along the line. finger_pts: scratch.
struct PointingRay {
  Eigen::Vector3d origin_W, dir_W;  // dir_W unit, from the knuckles out through the tip
};
std::optional<PointingRay> pointing_ray(const std::vector<Eigen::Vector3d>& pts,
                                        const Eigen::Vector3d& core, const Frame3& f,
                                        const Eigen::Vector3d& camera_W,
                                        std::vector<Eigen::Vector3d>& finger_pts);
// keeps the hand of a blob the forearm is joined to (hand_shape.cpp), in the points and mask:
// a blob longer than a hand is cut to a hand's length from its end nearer the camera, and a
// band of a forearm's width that runs from the arm's end (the cut, or the end nearer the
// user's body, face_W) is cut off where it ends, at the wrist
void cut_at_wrist(HandObservation& obs, const cv::Mat& z, const PinholeCamera& cam,
                  const std::optional<Eigen::Vector3d>& face_W);
// obs.features from the hand's points and mask; z: the depth (m); z_ref: the depth its
// metric area is taken at (contours, hull, outline: scratch; dt: a view large enough for the
// box grown by 2 pixels, which the distance transform writes into; occ: the known occluders'
// depth, full resolution, or empty: where they hide the hand, the outline they border)
void hand_features(HandObservation& obs, const cv::Mat& z, const PinholeCamera& cam,
                   double z_ref, const DetectorOptions& opt,
                   std::vector<std::vector<cv::Point>>& contours, std::vector<cv::Point>& hull,
                   cv::Mat& outline, cv::Mat& dt, const cv::Mat& occluders);

// The forest's trees in one array (forest.cpp), walked as cv::ml::DTrees walks them for
// RTrees::getVotes: at a split, the feature at most the threshold goes left. getVotes sets up
// each of the 150 trees' walks apart (a tenth of the detector's time went to it); the votes
// are the same (VisionForest.*). Made from a model whose features are all ordered and all
// used; empty (and getVotes asked) otherwise, and for a sample with a missing value.
struct FlatForest {
  struct Node {
    float c = 0;    // the split's threshold
    int var = -1;   // the split's feature; -1: a leaf
    int left = -1;  // the leaf's class index where var is -1
    int right = -1;
  };
  std::vector<Node> nodes;
  std::vector<int> roots;
  std::vector<int> labels;  // by class index: the class label (getVotes' row 0)
  bool empty() const { return roots.empty(); }
  // the forest of `trees` (kFeatures features), or an empty one where it cannot be flattened
  static FlatForest of(const cv::ml::RTrees& trees);
  // votes[class index] := the trees whose leaf is of that class; false (votes untouched)
  // where the sample has a value OpenCV takes as missing
  bool vote(const float* x, std::vector<int>& votes) const;
};

}  // namespace vision::detail

namespace vision {

struct GestureDetector::Model {
  cv::Ptr<cv::ml::RTrees> trees;
  detail::FlatForest flat;
};

}  // namespace vision
