#include "perception/camera_perception.h"

#include "perception/scene_view.h"
#include "perception/self_filter.h"

#include <limits>
#include <opencv2/imgproc.hpp>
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
      sensor_rng_(rng_.next()),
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
  check_sensor(options_.sensor);
  // this episode's user as the camera sees them, drawn once from the episode's stream
  user_ = draw_gesture_user(rng_, Split::any);
  sim_.set_user_skin(user_.hand.skin);  // their face in their own tone
  // before the user steps in, the robot looks at where gestures are shown, where it hands
  // legs over and at the table top, and keeps the depth it saw
  workspace_.capture(sim_, renderer_, options_.K, workspace_looks(sim_.scene()), options_.sensor,
                     sensor_rng_);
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

cv::Mat CameraPerception::known_mask(const render::Camera& camera, const cv::Mat& seen_depth,
                                     cv::Mat& occluders) {
  // depth and ids only: no shadows or shading for a mask (issue 16)
  const render::Frame f = renderer_.render(
      workspace_.robot_bodies(sim_, world_.task().held_leg()), camera, render::Shading::geometry);
  return self_filter_mask(seen_depth, f.depth, workspace_.expected_depth(camera),
                          options_.background_margin_m, options_.sensor, occluders);
}

vision::HandDetection CameraPerception::look(const ShownGesture& g, const GestureUser& user,
                                             const std::optional<Eigen::Vector3d>& near) {
  GestureView view = render_gesture(sim_, renderer_, options_.K, g, user, rng_);
  sim_.set_user_hand_shape(std::nullopt);  // the hand drops once the gesture was seen
  // the frame as the sensor delivers it, the hand moving a little (or in passing)
  const Eigen::Vector3d velocity =
      draw_hand_velocity(sensor_rng_, near ? 0.0 : options_.brief_prob);
  sense(view, options_.sensor, velocity, sensor_rng_);
  // self-filtering: the robot knows its own body, what it holds and the empty workspace, so it
  // blanks them from the depth image before it looks for a hand (a held leg and the legs on
  // the rack are skin-coloured); when it looks for the palm near a point, it also blanks
  // everything farther than the search radius from that point
  cv::Mat depth = view.frame.depth.clone();
  cv::Mat occluders;
  depth.setTo(0.0f, known_mask(view.camera, view.frame.depth, occluders));
  const vision::PinholeCamera cam = pinhole(view.camera);
  if (near) {
    const double r = options_.palm_look_m;
    for (int v = 0; v < depth.rows; ++v) {
      float* row = depth.ptr<float>(v);
      for (int u = 0; u < depth.cols; ++u)
        if (row[u] > 0.0f && (cam.unproject(u, v, row[u]) - *near).norm() > r) row[u] = 0.0f;
    }
  }
  // with the known scene blanked, a hand held low over the table is still a hand
  vision::DetectorOptions o = detector_.options();
  if (near) o.min_hand_height_m = 0.03;
  const vision::HandDetection d = detector_.detect(view.frame.rgb, depth, cam, o, occluders);
  last_ = d;
  if (on_view_) on_view_(view, d);
  return d;
}

std::optional<Eigen::Vector3d> CameraPerception::locate_palm(const Eigen::Vector3d& held_at,
                                                             const Eigen::Vector3d& near) {
  ShownGesture g;
  g.gesture = sim::Gesture::give_me;
  g.palm_at = held_at;
  const vision::HandDetection d = look(g, user_, near);
  if (!d.hand_found) return std::nullopt;
  return d.palm_W;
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

  // a user whose sign was not understood shows it again a little higher and to one side,
  // clear of whatever hid it (Robin's own arm, most often)
  GestureUser user = user_;
  if (repeats_ > 0) {
    const double k = std::min(repeats_, 4);
    user.scene.offset += Eigen::Vector3d(0, (repeats_ % 2 ? -0.05 : 0.05) * k, 0.05 * k);
  }
  const vision::HandDetection d = look(g, user, std::nullopt);
  out.confidence = d.confidence;
  if (d.gesture < 0) {
    out.discarded = true;
    ++repeats_;
    return out;
  }
  // what the robot waits for decides how it reads a sign: a thumb while it waits for an
  // instruction, or a hand shape while it waits for feedback, is not an answer: repeat
  const bool thumb = d.gesture == vision::kThumbUp || d.gesture == vision::kThumbDown;
  if (thumb != (shown.kind == task::Sign::Kind::feedback) ||
      (!thumb && hand_to_vocab_[d.gesture] < 0)) {
    out.discarded = true;
    ++repeats_;
    return out;
  }
  repeats_ = 0;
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
      ++repeats_;
      return out;
    }
    out.sign.target = *t;
  }
  return out;
}

}  // namespace perception
