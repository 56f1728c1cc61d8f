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

#include "app/eval_tally.h"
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
  double threshold = -1;         // < 0: the detector's defaults; else every class's
  double pointing_threshold = -1;  // < 0: as above; else a pointing reading's
  // sensor noise scales applied to an ideal dataset (made with --noise-scale 0); empty: the
  // images as stored. Several: a sweep (eval.json's "noise_sweep", DIR/noise_sweep.png)
  std::vector<double> noise_scales;
  std::string scenario;  // whose camera.sensor is applied ("" = the default scenario)
  // "" or a folder: a picture of each frame not read right (the first scale), ID_miss.png,
  // and of each pointing ray off its target, ID_aim.png
  std::string misses;
  bool quiet = false;
};

int cmd_dataset(const DatasetArgs& a, const std::string& default_scenario);
int cmd_train_detector(const TrainArgs& a, const std::string& default_scenario);
int cmd_eval_detector(const EvalArgs& a, const std::string& default_scenario);

// the shipped model: assets/models/gesture_detector.yml.gz under the asset root
std::string default_detector_model();

}  // namespace app
