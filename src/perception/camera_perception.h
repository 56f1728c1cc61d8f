// CameraPerception, the Perception seam's camera implementation (architecture.md): for each
// sign the virtual user shows, it poses the user's hand in the Bullet world (the 20-joint
// hand of sim/human_hand.h, this user's skin, size and wrist habits, pose noise from the
// episode's seed), renders Robin's head camera, and runs the OpenCV detector on the image.
// The loop gets what was detected, not what was shown: the gesture from the classifier, the
// pointed leg or location from the detected pointing ray's table point, the palm from the
// depth image. No ground truth leaks: the target and the palm come from the detector alone.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "perception/gesture_view.h"
#include "perception/sensor_model.h"
#include "perception/workspace_model.h"
#include "pil/rng.h"
#include "render/renderer.h"
#include "sim/sim_world.h"
#include "task/perception.h"
#include "task/task_vocabulary.h"
#include "task/world.h"
#include "vision/gesture_detector.h"

namespace perception {

struct CameraPerceptionOptions {
  render::Intrinsics K = render::Intrinsics::from_hfov(640, 480, 65.0);
  // how far (m, on the table) a pointing ray's table point may be from a leg or a location
  double target_radius_m = 0.12;
  // interaction effort per detection, drawn uniformly (section 4.2), as for the oracle
  double time_min_s = 1.5;
  double time_max_s = 2.5;
  // locate_palm: only what lies this near where the robot expects the palm is looked at (m)
  double palm_look_m = 0.2;
  // the head camera's sensor (camera.sensor; noise_scale 0: the ideal camera)
  SensorSpec sensor;
  // how often a sign is shown in passing, the hand still moving (draw_hand_velocity)
  double brief_prob = 0.05;
  // a seen pixel this near the empty workspace's depth (or farther) is the workspace (m; the
  // sensor's 3 sigma_z is added)
  double background_margin_m = 0.03;
};

class CameraPerception final : public task::Perception {
 public:
  // world: the task state (which legs are still on the rack); sim: where the hand is posed
  // and the camera is; the renderer needs a current context. Throws std::invalid_argument
  // naming a gesture of the vocabulary that has no hand pose (only the six of docs/hand.md
  // can be shown to the camera).
  CameraPerception(const task::TaskVocabulary& vocab, const task::World& world,
                   sim::SimWorld& sim, render::Renderer& renderer,
                   const vision::GestureDetector& detector, pil::Rng rng,
                   CameraPerceptionOptions options = {});

  task::Detection perceive(const task::Sign& shown) override;

  // The handover (PhysicalWorld::set_palm_eyes): the user holds the open hand out, palm up,
  // with its centre at held_at (the simulator's truth: it only poses the hand that is drawn);
  // renders the head camera as it looks now, blanks what the robot knows of the scene (its
  // own body, the leg it holds, the table and the legs on it) and everything farther than
  // palm_look_m from `near` (where the robot expects the palm), and returns the palm centre
  // the detector finds there, or nothing when it finds no hand.
  std::optional<Eigen::Vector3d> locate_palm(const Eigen::Vector3d& held_at,
                                             const Eigen::Vector3d& near);
  // called with every rendered view and its detection (image dumps, the viewer)
  void on_view(std::function<void(const GestureView&, const vision::HandDetection&)> f) {
    on_view_ = std::move(f);
  }

  const GestureUser& user() const { return user_; }
  const WorkspaceModel& workspace() const { return workspace_; }
  // the last detection, for tests and the trace
  const std::optional<vision::HandDetection>& last() const { return last_; }

 private:
  std::optional<task::Target> target_of(const Eigen::Vector3d& table_point) const;
  Eigen::Vector3d aim_of(const task::Target& t) const;
  // what the robot knows of what it sees from `camera`: its own body and the leg it holds
  // (its model at its joint angles: where the model is drawn and the seen depth is not nearer
  // than the model's, 2 cm) and the empty workspace (where the seen depth is at or beyond the
  // workspace's, within background_margin_m). occluders: its own bodies' depth (m) where they
  // are seen, 0 elsewhere, which the detector joins a hand's pieces across
  cv::Mat known_mask(const render::Camera& camera, const cv::Mat& seen_depth, cv::Mat& occluders);
  // poses and renders the hand, blanks the known (and, with `near`, all that is farther than
  // palm_look_m from it) and detects (on_view, last())
  vision::HandDetection look(const ShownGesture& g, const GestureUser& user,
                             const std::optional<Eigen::Vector3d>& near);
  WorkspaceModel workspace_;

  const task::TaskVocabulary& vocab_;
  const task::World& world_;
  sim::SimWorld& sim_;
  render::Renderer& renderer_;
  const vision::GestureDetector& detector_;
  pil::Rng rng_;
  pil::Rng sensor_rng_;  // the sensor's draws and the hand's motion, apart from the user's
  CameraPerceptionOptions options_;
  GestureUser user_;
  std::vector<int> vocab_to_hand_;    // instruction gesture -> vision gesture index
  std::vector<int> hand_to_vocab_;    // vision gesture index -> instruction gesture, or -1
  std::function<void(const GestureView&, const vision::HandDetection&)> on_view_;
  std::optional<vision::HandDetection> last_;
  int repeats_ = 0;  // discards in a row: the user moves the hand a little for each
};

}  // namespace perception
