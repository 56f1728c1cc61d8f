#include "perception/camera_perception.h"

#include <limits>
#include <stdexcept>

namespace perception {

CameraPerception::CameraPerception(const task::TaskVocabulary& vocab, const task::World& world,
                                   sim::SimWorld& sim, render::Renderer& renderer,
                                   const vision::GestureDetector& detector, pil::Rng rng,
                                   CameraPerceptionOptions options)
    : vocab_(vocab),
      world_(world),
      sim_(sim),
      renderer_(renderer),
      detector_(detector),
      rng_(rng),
      options_(options),
      hand_to_vocab_(vision::kGestures, -1) {
  const pil::Vocabulary& v = vocab_.vocab();
  for (int g = 0; g < v.num_gestures(); ++g) {
    const auto h = vision::gesture_from_name(v.gesture(g));
    if (!h || *h < 0 || *h == vision::kThumbUp || *h == vision::kThumbDown)
      throw std::invalid_argument("gesture '" + v.gesture(g) +
                                  "' has no hand pose the camera can see; the camera perception "
                                  "shows pointing, give_me, grasp and release");
    vocab_to_hand_.push_back(*h);
    hand_to_vocab_[*h] = g;
  }
  // this episode's user as the camera sees them, drawn once from the episode's stream
  user_ = draw_gesture_user(rng_, Split::any);
}

Eigen::Vector3d CameraPerception::aim_of(const task::Target& t) const {
  const double z = sim_.scene().table_height;
  if (t.kind == task::Target::Kind::object) {
    const Eigen::Vector3d p = sim_.leg_pose(t.id).translation();
    return {p.x(), p.y(), z};
  }
  const Eigen::Vector2d& l = sim_.scene().locations.at(t.id);
  return {l.x(), l.y(), z};
}

std::optional<task::Target> CameraPerception::target_of(const Eigen::Vector3d& q) const {
  // the nearest leg still on the rack, or location, to the detected table point
  std::optional<task::Target> best;
  double best_d = options_.target_radius_m;
  const task::TableAssembly& task = world_.task();
  for (int i = 0; i < task.legs_total() && i < sim_.num_legs(); ++i) {
    if (task.leg(i) != task::LegState::stack) continue;
    const double d = (aim_of({task::Target::Kind::object, i}) - q).head<2>().norm();
    if (d < best_d) best = task::Target{task::Target::Kind::object, i}, best_d = d;
  }
  for (int k = 0; k < task.layout().locations; ++k) {
    const double d = (aim_of({task::Target::Kind::location, k}) - q).head<2>().norm();
    if (d < best_d) best = task::Target{task::Target::Kind::location, k}, best_d = d;
  }
  return best;
}

task::Detection CameraPerception::perceive(const task::Sign& shown) {
  task::Detection out;
  out.duration_s = rng_.uniform(options_.time_min_s, options_.time_max_s);

  ShownGesture g;
  if (shown.kind == task::Sign::Kind::feedback) {
    g.gesture = shown.id == 0 ? sim::Gesture::thumb_up : sim::Gesture::thumb_down;
  } else {
    g.gesture = static_cast<sim::Gesture>(vocab_to_hand_.at(shown.id));
    if (shown.target.kind != task::Target::Kind::none) g.target = aim_of(shown.target);
  }
  if (g.gesture == sim::Gesture::pointing && !g.target) {
    // a pointing gesture that means no particular target: the user points at the next leg
    const int next = world_.task().next_stack_leg();
    g.target = next >= 0 ? aim_of({task::Target::Kind::object, next})
                         : aim_of({task::Target::Kind::location, 0});
  }

  GestureView view = render_gesture(sim_, renderer_, options_.K, g, user_, rng_);
  sim_.set_user_hand_shape(std::nullopt);  // the hand drops once the gesture was seen
  const vision::HandDetection d =
      detector_.detect(view.frame.rgb, view.frame.depth, pinhole(view.camera));
  last_ = d;
  if (on_view_) on_view_(view, d);
  out.confidence = d.confidence;
  if (d.gesture < 0) {
    out.discarded = true;
    return out;
  }
  if (on_palm_) on_palm_(d.palm_W);
  // what the robot waits for decides how it reads a sign: a thumb while it waits for an
  // instruction, or a hand shape while it waits for feedback, is not an answer: repeat
  const bool thumb = d.gesture == vision::kThumbUp || d.gesture == vision::kThumbDown;
  if (thumb != (shown.kind == task::Sign::Kind::feedback) ||
      (!thumb && hand_to_vocab_[d.gesture] < 0)) {
    out.discarded = true;
    return out;
  }
  if (thumb) {
    out.sign.kind = task::Sign::Kind::feedback;
    out.sign.id = d.gesture == vision::kThumbUp ? 0 : 1;
    return out;
  }
  out.sign.kind = task::Sign::Kind::instruction;
  out.sign.id = hand_to_vocab_[d.gesture];
  if (d.gesture == vision::kPointing) {
    const auto t = d.table_point_W ? target_of(*d.table_point_W) : std::nullopt;
    if (!t) {  // pointing at nothing the robot knows: the user has to point again
      out.discarded = true;
      return out;
    }
    out.sign.target = *t;
  }
  return out;
}

}  // namespace perception
