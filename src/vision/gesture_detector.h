// The OpenCV gesture detector: one RGB-D frame of the head camera (colour, depth, the camera's
// intrinsics and pose) to a hand, its gesture among the six of docs/hand.md or none, a
// confidence, the palm's 3D position and, for pointing, the 3D pointing ray and the table
// point it hits. It sees only the images and the camera: never the simulator's instance ids
// or hand model. OpenCV and Eigen only (no sim/, render/ or pil/). See docs/vision.md.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vision {

// the gestures, in this order (the same as sim::Gesture's)
constexpr int kGestures = 6;
enum GestureId : int {
  kNone = -1,  // no hand, or a hand below the confidence threshold (a discard)
  kPointing = 0,
  kGiveMe = 1,
  kGrasp = 2,
  kRelease = 3,
  kThumbUp = 4,
  kThumbDown = 5,
};
// "pointing", "give_me", "grasp", "release", "thumb_up", "thumb_down"; "none" for -1
const char* gesture_name(int gesture);
// the index of a gesture's name (-1 for "none"); nullopt for an unknown name
std::optional<int> gesture_from_name(std::string_view name);

// A pinhole camera in OpenCV's convention: x right, y down, z forward; pixel (u, v) has its
// centre at integer coordinates. X_WC is the camera's pose in the world (z up).
struct PinholeCamera {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();

  // the world point at pixel (u, v) with depth z (the camera-frame z, metres)
  Eigen::Vector3d unproject(double u, double v, double z) const;
  // the pixel (u, v) and depth of a world point; nullopt behind the camera
  std::optional<Eigen::Vector3d> project(const Eigen::Vector3d& p_W) const;
};

struct DetectorOptions {
  // below this confidence a found hand is a discard (gesture -1); chosen on the validation
  // set for the shipped model (docs/vision.md), and app::Scenario's camera.threshold default
  double confidence_threshold = 0.45;
  // a hand read as pointing needs only this share: in the loop a pointing reading must also aim
  // at a target the robot knows (its ray within 12 cm of a leg or a location, else the user
  // points again), and while the robot waits for feedback it is no answer. Chosen on seeds 14
  // to 17 (docs/vision.md, the sixteenth pass), and app::Scenario's camera.pointing_threshold
  // default
  double pointing_threshold = 0.35;
  // the plane a pointing ray is cut with: the table top, z = table_height (world, metres)
  double table_height = 0.75;
  // depth beyond this (metres) is ignored when looking for the hand
  double max_depth_m = 2.5;
  // fewest hand pixels for a hand to count as found
  int min_hand_pixels = 150;
  // a hand's centre lies at least this high above the table (skin-coloured legs lying on it
  // are not hands); lower it where the known scene was blanked from the depth image
  double min_hand_height_m = 0.1;
  // where the user's face is (world; the robot looks at it for feedback): a skin blob this
  // near it is the face, not a hand. nullopt: faces are not told apart
  std::optional<Eigen::Vector3d> face_W;
  double face_radius_m = 0.2;
};

struct HandDetection {
  bool hand_found = false;
  int gesture = kNone;      // 0..5, or -1: no hand, or a discard (confidence too low)
  int best = kNone;         // the classifier's best class even when discarded (-1: no hand)
  double confidence = 0.0;  // in [0, 1]: the best class's share of the votes for a gesture
  std::array<double, kGestures> scores{};            // each class's share
  cv::Rect box;                                      // the hand's bounding box in the image
  int pixels = 0;                                    // hand pixels
  Eigen::Vector3d palm_W = Eigen::Vector3d::Zero();  // the palm's centre (world)
  // pointing: the ray along the extended index finger (world), from about its knuckle out
  // through its tip, and where it meets the table plane (nullopt: it does not, e.g. upwards)
  bool has_ray = false;
  Eigen::Vector3d ray_origin_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d ray_dir_W = Eigen::Vector3d::UnitX();  // unit
  std::optional<Eigen::Vector3d> table_point_W;

  bool discarded() const { return hand_found && gesture == kNone; }
};

// What the detector measures of a hand before it classifies it (exposed for training, the
// tests and the docs): the segmented hand, its 3D points and the feature vector.
struct HandObservation {
  bool found = false;
  cv::Mat mask;  // CV_8UC1 over the whole image, 255 on the hand
  cv::Rect box;
  int pixels = 0;
  std::vector<Eigen::Vector3d> points_W;  // the hand pixels' 3D points (subsampled)
  Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();
  cv::Point core;               // the mask's innermost pixel (the palm's core)
  Eigen::Vector3d core_W = Eigen::Vector3d::Zero();  // its 3D point
  int completed = 0;  // mask pixels hidden by a known occluder and completed (of `pixels`)
  std::vector<float> features;  // kFeatureSize values
};

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GestureDetector {
 public:
  // the length of a feature vector
  static int feature_size();

  // an untrained detector: detect() still finds the hand but reports no gesture
  explicit GestureDetector(DetectorOptions options = {});
  ~GestureDetector();
  GestureDetector(GestureDetector&&) noexcept;
  GestureDetector& operator=(GestureDetector&&) noexcept;

  // reads a model written by save(); throws ModelError naming the file when it is missing,
  // unreadable, not a gesture model or of another feature version
  static GestureDetector load(const std::string& file, DetectorOptions options = {});
  // writes the model (OpenCV FileStorage, YAML or XML by the extension); throws ModelError
  // naming the file
  void save(const std::string& file) const;
  bool trained() const;

  // bgr: CV_8UC3; depth: CV_32FC1 in metres or CV_16UC1 in millimetres, 0 = no depth; both
  // the same size. Throws std::invalid_argument for images of the wrong type or size.
  // occluders (optional, the same size and types as depth): the depth of what the robot knows
  // lies in the view and has blanked from `depth` (its own arm, the leg it holds; 0
  // elsewhere). Where such a body lies in front of a hand, the hand's pieces on either side
  // of it are one hand, and the pixels it hides between them are completed (docs/vision.md).
  // Reuses the detector's scratch images: after the first frame of a size, a frame allocates
  // no full-frame image of its own.
  HandDetection detect(const cv::Mat& bgr, const cv::Mat& depth, const PinholeCamera& cam) const;
  // the same with other options than the detector's own (the classifier stays the same)
  HandDetection detect(const cv::Mat& bgr, const cv::Mat& depth, const PinholeCamera& cam,
                       const DetectorOptions& options, const cv::Mat& occluders = {}) const;
  // the segmentation and features alone of the first candidate (the skin blob most in front)
  HandObservation observe(const cv::Mat& bgr, const cv::Mat& depth, const PinholeCamera& cam) const;
  HandObservation observe(const cv::Mat& bgr, const cv::Mat& depth, const PinholeCamera& cam,
                          const DetectorOptions& options) const;
  // every candidate detect() looks at (up to three, the most in front first), each segmented
  // as a hand; those not found are left out
  std::vector<HandObservation> observe_candidates(const cv::Mat& bgr, const cv::Mat& depth,
                                                  const PinholeCamera& cam,
                                                  const cv::Mat& occluders = {}) const;

  // the label of a candidate that is not a hand (a sleeve, a leg, the body), beside 0..5
  static constexpr int kNotAHand = kGestures;
  // trains the classifier on feature vectors (feature_size() each) and their labels (0..5, or
  // kNotAHand); deterministic: the same samples in the same order give the same model
  void train(const std::vector<std::vector<float>>& features, const std::vector<int>& labels);

  const DetectorOptions& options() const { return options_; }
  DetectorOptions& options() { return options_; }

 private:
  struct Model;
  struct Scratch;
  // fills s.obs (its mask a view of s's buffer) from the frame; s.z holds the depth in metres
  void observe_into(Scratch& s, const cv::Mat& bgr, const cv::Mat& depth, const PinholeCamera& cam,
                    const DetectorOptions& options) const;
  // the frame's hand candidates into s, in rank order
  static void find_candidates(Scratch& s, const cv::Mat& bgr, const cv::Mat& depth,
                              const PinholeCamera& cam, const DetectorOptions& options,
                              const cv::Mat& occluders = {});
  // s.obs from candidate k; false when no hand is found there
  static bool segment(Scratch& s, int k, const cv::Mat& bgr, const PinholeCamera& cam,
                      const DetectorOptions& options);
  // each gesture's share of the votes for a gesture of the forest's trees, for an observation
  // (of a trained detector); false (scores 0) when most trees vote "not a hand"
  bool classify(const HandObservation& obs, std::array<double, kGestures>& scores) const;
  HandDetection detect_with(Scratch& s, const cv::Mat& bgr, const cv::Mat& depth,
                            const PinholeCamera& cam, const DetectorOptions& options,
                            const cv::Mat& occluders) const;

  DetectorOptions options_;
  std::unique_ptr<Model> model_;
  // the images and vectors one frame needs, kept from frame to frame so that a frame of the
  // same size allocates no full-frame buffer (a heap that grows and trims each frame costs
  // more than the detection: docs/vision.md). A call that finds them in use by another thread
  // works on its own, so detect() stays safe to call concurrently.
  std::unique_ptr<Scratch> scratch_;
};

// geometry used by the detector (world frame)
// where the ray origin + t dir (t > 0) meets the plane z = height; nullopt when it does not
std::optional<Eigen::Vector3d> intersect_plane_z(const Eigen::Vector3d& origin,
                                                 const Eigen::Vector3d& dir, double height);
// the median-depth 3D point of the pixels of `mask` (CV_8UC1) within `box`: depth CV_32FC1
// in metres (0 = none); nullopt when no pixel has depth
std::optional<Eigen::Vector3d> median_point(const cv::Mat& depth_m, const cv::Mat& mask,
                                            const PinholeCamera& cam);

}  // namespace vision
