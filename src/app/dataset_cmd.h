// pilsim dataset, train-detector and eval-detector: rendered, labelled gesture images of the
// virtual user's hand (perception/gesture_view.h), the detector's classifier trained on them
// (vision/gesture_detector.h), and its accuracy, confusion and pointing error. See
// docs/vision.md for the dataset's format.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/gesture_scene.h"
#include "app/scenario.h"
#include "perception/gesture_view.h"
#include "perception/sensor_model.h"
#include "vision/gesture_detector.h"

namespace app {

struct DatasetArgs {
  std::string scenario, out;
  int n = 600;
  std::uint64_t seed = 1;
  std::string split = "train";  // train, held_out, shifted, any
  double noise_scale = -1;      // < 0: the scenario's camera.sensor.noise_scale
  double held_leg_share = -1;   // < 0: kHeldLegShare (app/gesture_scene.h)
  bool quiet = false;
};
struct TrainArgs {
  std::string dir, out = "assets/models/gesture_detector.yml.gz";
  // sensor noise scales applied to an ideal dataset, each sample once at each (augmentation);
  // empty: the images as stored
  std::vector<double> noise_scales;
  std::string scenario;  // whose camera.sensor is applied ("" = the default scenario)
  bool quiet = false;
};
struct EvalArgs {
  std::string dir, model, json;  // model "": the shipped one; json "": <dir>/eval.json
  double threshold = -1;         // < 0: the detector's default
  // sensor noise scales applied to an ideal dataset (made with --noise-scale 0); empty: the
  // images as stored. Several: a sweep (eval.json's "noise_sweep", DIR/noise_sweep.png)
  std::vector<double> noise_scales;
  std::string scenario;  // whose camera.sensor is applied ("" = the default scenario)
  // "" or a folder: a picture of each frame not read right (the first scale), ID_miss.png
  std::string misses;
  bool quiet = false;
};

int cmd_dataset(const DatasetArgs& a, const std::string& default_scenario);
int cmd_train_detector(const TrainArgs& a, const std::string& default_scenario);
int cmd_eval_detector(const EvalArgs& a, const std::string& default_scenario);

// the shipped model: assets/models/gesture_detector.yml.gz under the asset root
std::string default_detector_model();

// how far (m, on the table) a pointing ray's table point may lie from its target for the robot
// to take that target (perception::CameraPerceptionOptions::target_radius_m's default)
inline constexpr double kTargetRadius = 0.12;

// the tally of an evaluation
struct EvalTally {
  using Confusion = std::array<std::array<int, vision::kGestures + 1>, vision::kGestures>;
  // rows: the shown gesture; columns: the detected one, the last "none" (discarded or no hand)
  Confusion confusion{};
  // the same over the views with at least kHandSeen of the hand seen
  Confusion confusion_seen{};
  std::vector<double> pointing_error_m;   // table point to target, pointing detected as such
  std::vector<double> palm_error_m;       // give_me detected as such
  std::vector<double> target_distance_m;  // palm to target of the pointing samples
  std::vector<double> seconds;            // detector time per frame
  // visible: the share of the hand's pixels seen (1 where the dataset does not say)
  void add(int shown, const vision::HandDetection& d, const perception::GestureTruth& t,
           double seconds, double visible = 1.0);
  double accuracy(int g) const;       // detected as itself / shown
  double accuracy_seen(int g) const;  // the same, of the views with the hand seen
  // the share of the rays of pointing detected as such whose table point lies within
  // `radius` of the target: those the robot takes for the target aimed at
  // (camera_perception.h's target_radius_m, 0.12 m); 0 when there are none
  double rays_on_target(double radius = kTargetRadius) const;
  nlohmann::json json() const;
  std::string text() const;
};

// the median and the p-th quantile (p in [0, 1]) of values (0 when empty)
double quantile(std::vector<double> v, double p);

}  // namespace app
