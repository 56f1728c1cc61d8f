// A scenario file (docs/scenario.md): the task, the vocabularies, the virtual user, the
// detector, the protocol's windows, the method, the seed, the sweep and the expectations of
// `pilsim check`. Every field has a default; every unknown field is an error.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/json_reader.h"
#include "loop/episode.h"
#include "perception/sensor_spec.h"
#include "sim/scene.h"
#include "task/symbolic_world.h"
#include "task/task_vocabulary.h"
#include "user/noisy_oracle.h"
#include "user/virtual_user.h"

namespace app {

// what `pilsim check` asserts about an episode
struct Expect {
  std::optional<bool> all_legs_delivered;
  // every leg delivered or lost (counted), none left unaccounted when the episode ended
  std::optional<bool> all_legs_accounted;
  struct Bound {
    std::string metric;
    std::optional<double> min, max;
  };
  std::vector<Bound> metrics;
  struct Learnt {
    int gesture, action, by_step;
  };
  std::vector<Learnt> learnt;  // g -> a accepted at least once by step k
  struct Prediction {
    int step, gesture;  // after the action executed at row `step`, g_{t+1} = gesture
  };
  std::vector<Prediction> predictions;
  struct Row {
    int step, action;
    std::optional<bool> ok;  // the feedback, if given
  };
  std::vector<Row> rows;  // a_{t+1} (and f_{t+1}) at row `step`
  bool empty() const {
    return !all_legs_delivered && !all_legs_accounted && metrics.empty() && learnt.empty() && predictions.empty() &&
           rows.empty();
  }
};

struct Scenario {
  std::string file;  // where it was read from
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  std::string method = "pil2";
  std::string world = "symbolic";
  std::string perception = "oracle";
  task::TaskVocabulary vocab = task::TaskVocabulary::paper();
  task::TaskLayout layout;
  user::UserProfile user;
  user::DetectorModel detector;
  task::TimingModel timing;
  loop::EpisodeConfig protocol;
  // protocol.face_for_feedback as the file says; unset: on with the camera perception
  std::optional<bool> face_for_feedback;
  // the physical world (--world physical): simulation settings and arm speed
  struct Physics {
    double rate_hz = 240.0;
    int solver_iterations = 15;  // measured for grasps and tracking: docs/performance.md
    double speed_scale = 0.5;  // share of the joints' speed limits the arm uses
    std::string planner = "rrt_connect";  // OMPL planner for moves whose straight path is blocked
    double plan_time_s = 1.0;             // time budget of one planning query
    double user_margin_m = 0.03;  // the arm keeps this far from the user's body and hand
    // an external joint torque above this share of the joint's rating stops the arm (0: off)
    double collision_torque_share = 0.2;
  } physics;
  // faults on purpose in the physical world (docs/scenario.md "faults"), drawn from the seed
  struct Faults {
    double grasp_strength_scale = 1.0;  // times the grasp's hold (40 N)
    double friction_scale = 1.0;        // times the legs' friction
    double palm_away_prob = 0.0;        // the user's palm moves away as Robin lets go ...
    double palm_away_m = 0.1;           // ... this far
    double handover_error_m = 0.0;      // the palm Robin saw is off by up to this
    double knock_over_prob = 0.0;       // a leg put out on the rack is knocked onto the table
  } faults;
  // more on the work surface of the physical scene (docs/scenario.md "scene")
  std::vector<sim::Obstacle> obstacles;
  // the robot-head camera (robin-facts.md: the left eye's wide-angle camera) and the
  // overview camera: image size and horizontal field of view
  struct Camera {
    int width = 640;
    int height = 480;
    double hfov_deg = 65.0;
    // the camera perception's gesture detector: its model file ("" = the shipped
    // assets/models/gesture_detector.yml.gz) and the confidence below which it discards, a
    // pointing reading's apart (vision::DetectorOptions's defaults: a test checks that they
    // agree)
    std::string model;
    double threshold = 0.45;
    double pointing_threshold = 0.35;  // the same for a hand read as pointing
    // the head camera's RGB-D sensor (camera.sensor; perception/sensor_model.h): noise_scale
    // 0 is the ideal camera, 1 the sensor described; --noise-scale overrides it
    perception::SensorSpec sensor;
  } camera;
  struct Sweep {
    std::vector<std::string> methods;
    std::vector<double> rates{0.6, 0.8, 1.0};
    // the camera perception's conditions (sweep --perception camera); empty: the camera's own
    // camera.sensor.noise_scale
    std::vector<double> noise_scales;
    int reps = 20;
  } sweep;
  // the user study of section 4.3 (`pilsim sweep` runs it when present): participants
  // with their own seeds and habits, each assembling once with each behaviour
  struct Study {
    int participants = 22;
    int group_1 = 11;  // the first group_1 meet the reactive robot first, the rest proactive
    std::string reactive = "reactive";
    std::string proactive = "pil2";
    // each participant's habits, drawn from its seed: palm_prob is one of `palm_habits`
    // (always palm, always place, either), the others uniformly from [min, max]
    std::vector<double> palm_habits{1.0, 0.0, 0.5};
    std::array<double, 2> thumb_up_when_right{0.0, 0.2};
    std::array<double, 2> early_gesture_prob{0.0, 0.2};
    std::array<double, 2> unseen_prob{0.0, 0.15};
  };
  std::optional<Study> study;
  std::string learnt_file;  // learnt associations to start from ("" = none)
  Expect expect;
};

// reads and validates a scenario; throws InputError naming file, JSON path and expectation
Scenario load_scenario(const std::string& file);
// the same from a JSON value (file names the source in messages)
Scenario parse_scenario(const nlohmann::json& j, const std::string& file);

// the metrics `expect.metrics` may bound (the numeric fields of metrics.json)
const std::vector<std::string>& metric_names();
// the physical world's metrics an expect block may bound (metrics.json; docs/metrics.md)
const std::vector<std::string>& world_metric_names();

}  // namespace app
