// The seams of the loop as the viewer's session wires them (session.h): the perception that
// poses the virtual hand and keeps what the detector saw, the policy the panels read, the world
// whose every gaze becomes a pause, and the person in the loop. Only session.cpp includes it.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "app/factory.h"
#include "app/view/session.h"
#include "perception/camera_perception.h"
#include "perception/gesture_view.h"
#include "perception/hand_draws.h"
#include "perception/scene_view.h"
#include "pil/anticipation.h"
#include "pil/association_table.h"
#include "pil/policy.h"
#include "sim/human_hand.h"
#include "user/noisy_oracle.h"

namespace app::view::detail {

struct Stop {};  // thrown from a pause to end the episode early (quit, or max_steps reached)

// the gesture name the hand model knows for a sign
inline std::optional<sim::Gesture> hand_gesture(const pil::Vocabulary& v, const task::Sign& s) {
  if (s.kind == task::Sign::Kind::feedback)
    return s.id == 0 ? sim::Gesture::thumb_up : sim::Gesture::thumb_down;
  if (s.id < 0 || s.id >= v.num_gestures()) return std::nullopt;
  return sim::gesture_from_name(v.gesture(s.id));
}

// The perception seam as the viewer wires it. With the oracle the virtual hand is posed in
// the scene for every shown sign (so the window and the head camera see it), then the sign
// goes to the oracle (NoisyOracle). With the camera the CameraPerception poses the hand itself,
// renders the head camera and runs the detector; it drops the hand once seen, and this puts it
// back in the scene (the hand keeps showing the sign until the robot acts, as with the oracle:
// only the snapshot changes, never the physics) and keeps what the detector saw for the panel.
// The camera perception is made on the worker thread (it renders on the worker's own GL
// context), so it is set once the worker has it.
class ViewPerception final : public task::Perception {
 public:
  ViewPerception(sim::SimWorld& sim, const task::World& world, const pil::Vocabulary& v,
                 std::uint64_t seed)
      : sim_(sim), world_(world), v_(v), noise_(pil::Rng::derive(seed, "view_hand")) {
    pil::Rng r = pil::Rng::derive(seed, "view_hand_params");
    params_ = perception::draw_hand_params(r);
    sim_.set_user_skin(params_.skin);
  }
  void set_oracle(task::Perception* p) { oracle_ = p; }
  void set_camera(perception::CameraPerception* c) {
    camera_ = c;
    if (c) scene_ = c->user().scene;  // kept once the worker's camera perception is gone
    if (c) sim_.set_user_skin(c->user().hand.skin);
  }

  task::Detection perceive(const task::Sign& shown) override {
    if (camera_) {
      posed_.reset();
      task::Detection d = camera_->perceive(shown);
      if (posed_) {
        sim_.set_user_hand_shape(sim::hand_bodies(posed_->hand));
        shown_ = sim::gesture_name(posed_->gesture);
      }
      seen.taken = taken_words(d);
      return d;
    }
    if (!oracle_) throw std::logic_error("view: no perception set");
    pose(shown);
    return oracle_->perceive(shown);
  }
  // the camera perception's view (its on_view): the posed hand and what the detector read
  void saw(const perception::GestureView& view, const vision::HandDetection& d) {
    posed_ = view.truth;
    ++seen.views;
    seen.shown = sim::gesture_name(view.truth.gesture);
    seen.detected = !d.hand_found ? "no hand" : d.gesture < 0 ? "discard" : vision::gesture_name(d.gesture);
    seen.best = d.best >= 0 ? vision::gesture_name(d.best) : "";
    seen.confidence = d.confidence;
    seen.in_view = view.truth.in_view;
    seen.taken.clear();
    cv::Mat rgb;
    cv::cvtColor(view.frame.rgb, rgb, cv::COLOR_BGR2RGB);
    if (d.hand_found) {
      const cv::Scalar c = d.gesture >= 0 ? cv::Scalar(40, 220, 60) : cv::Scalar(240, 60, 40);
      cv::rectangle(rgb, d.box, c, 2);
      cv::putText(rgb, seen.detected + (d.best >= 0 ? " " + fmt_conf(d.confidence) : ""),
                  cv::Point(d.box.x, std::max(16, d.box.y - 6)), cv::FONT_HERSHEY_SIMPLEX, 0.6, c,
                  2, cv::LINE_AA);
    }
    seen.rgb = rgb;
  }
  void pose(const task::Sign& shown) {
    shown_.clear();
    const auto g = hand_gesture(v_, shown);
    if (!g) return;
    sim::GestureRequest req;
    req.gesture = *g;
    req.palm_centre = sim_.user_hand().translation();
    req.viewer = sim_.link_pose(sim_.model().link("left_eye_camera")).translation();
    if (*g == sim::Gesture::pointing) {
      const task::TableAssembly& t = world_.task();
      if (shown.target.kind == task::Target::Kind::location)
        req.target = sim_.scene().location(shown.target.id);
      else if (shown.target.kind == task::Target::Kind::object && shown.target.id >= 0)
        req.target = sim_.leg_pose(shown.target.id).translation();
      else if (t.object_target() >= 0)
        req.target = sim_.leg_pose(t.object_target()).translation();
      else
        req.target = sim_.scene().location(0);
    }
    try {
      sim_.set_user_hand_shape(sim::hand_bodies(perception::pose_gesture(req, params_, noise_)));
      shown_ = sim::gesture_name(*g);
    } catch (const std::invalid_argument&) {
      sim_.set_user_hand_shape(std::nullopt);  // a pose the hand cannot take: the palm
    }
  }
  void clear() {
    sim_.set_user_hand_shape(std::nullopt);
    shown_.clear();
    posed_.reset();
  }
  const std::string& shown() const { return shown_; }
  // the camera perception's posed hand, while it shows the sign (nullopt: the oracle's, or none)
  const std::optional<perception::GestureTruth>& posed() const { return posed_; }
  // the camera's user's scene (the shirt colour), once a camera perception was set
  const std::optional<perception::SceneVariation>& scene() const { return scene_; }

  Seen seen;  // the camera perception's last view (worker side)

 private:
  static std::string fmt_conf(double c) {
    char b[16];
    std::snprintf(b, sizeof b, "%.2f", c);
    return b;
  }
  std::string taken_words(const task::Detection& d) const {
    if (d.discarded) return "discard";
    if (d.sign.kind == task::Sign::Kind::feedback) return d.sign.id == 0 ? "thumb_up" : "thumb_down";
    std::string s = v_.gesture(d.sign.id);
    if (d.sign.target.kind == task::Target::Kind::object)
      s += " at leg " + std::to_string(d.sign.target.id);
    else if (d.sign.target.kind == task::Target::Kind::location)
      s += " at location " + std::to_string(d.sign.target.id);
    return s;
  }

  sim::SimWorld& sim_;
  const task::World& world_;
  const pil::Vocabulary& v_;
  pil::Rng noise_;
  sim::HandParams params_;
  std::string shown_;
  task::Perception* oracle_ = nullptr;
  perception::CameraPerception* camera_ = nullptr;
  std::optional<perception::GestureTruth> posed_;
  std::optional<perception::SceneVariation> scene_;
};

// the policy as the panels see it: every call forwarded, the last state, proposal,
// rejections and prediction kept
class ObservedPolicy final : public pil::Policy {
 public:
  explicit ObservedPolicy(pil::Policy& inner) : p_(inner) {}
  const std::string& name() const override { return p_.name(); }
  bool proactive() const override { return p_.proactive(); }
  void begin_state(const pil::State& s) override {
    if (!state || !(*state == s)) rejected = {};
    state = s;
    p_.begin_state(s);
  }
  pil::Proposal propose(const pil::State& s, pil::ActionMask c) override {
    if (!state || !(*state == s)) rejected = {};
    state = s;
    cands = c;
    proposal = p_.propose(s, c);
    return *proposal;
  }
  void feedback(const pil::State& s, int a, bool ok) override {
    if (!ok) rejected.set(a);
    p_.feedback(s, a, ok);
  }
  void executed(const pil::State& s, int a) override {
    rejected = {};
    p_.executed(s, a);
  }
  void end_episode() override { p_.end_episode(); }
  bool knows(const pil::State& s) const override { return p_.knows(s); }
  std::optional<int> predict_next_gesture(const pil::State& s, int a) override {
    prediction = p_.predict_next_gesture(s, a);
    return prediction;
  }
  pil::Correction correct_gesture(int g, const pil::State& sp, int a, int h, pil::ActionMask al,
                                  bool hp) override {
    return p_.correct_gesture(g, sp, a, h, al, hp);
  }
  pil::Knowledge knowledge() const override { return p_.knowledge(); }
  void load(const pil::Knowledge& k) override { p_.load(k); }

  std::optional<pil::State> state;
  std::optional<pil::Proposal> proposal;
  pil::ActionMask cands, rejected;
  std::optional<int> prediction;

 private:
  pil::Policy& p_;
};

// the world as the viewer sees it: every gaze held becomes a pause with its cue. The face
// gaze's cue points where the ready gaze really looks (PhysicalOptions::ready_gaze_target when
// set, else the face). With the protocol's face_for_feedback the face gaze that follows each
// action gaze is the loop's "feedback" phase: its cue is set here and the loop's observer
// pauses for it. Else, with alternate_face, each action gaze is followed by a face gaze here
// (its time counts into NT).
class ObservedWorld final : public task::World {
 public:
  ObservedWorld(physical::PhysicalWorld& inner, const sim::SimWorld& sim, ViewPerception& hand,
                bool face_for_feedback, bool alternate, std::function<void(const Cue&)> held)
      : w_(inner),
        sim_(sim),
        hand_(hand),
        face_for_feedback_(face_for_feedback),
        alternate_(alternate && !face_for_feedback),
        held_(std::move(held)) {}
  const task::TableAssembly& task() const override { return w_.task(); }
  void point_at(const task::Target& t) override { w_.point_at(t); }
  task::ActionOutcome execute(int a) override {
    feedback_next_ = false;
    hand_.clear();  // the user's hand moves on: it stops showing the gesture
    return w_.execute(a);
  }
  double gaze(int e) override {
    const pil::Vocabulary& v = w_.task().vocabulary().vocab();
    double d = w_.gaze(e);
    if (e == v.ready_gaze()) {
      if (feedback_next_) {  // looking back for the feedback: the loop's "feedback" pause
        feedback_next_ = false;
        cue = make_cue(sim_, w_.task(), e, announced_, true, targets());
        return d;
      }
      cue = make_cue(sim_, w_.task(), e, -1, false, targets());
      hold(d);
      return d;
    }
    announced_ = announced_of(e);
    cue = make_cue(sim_, w_.task(), e, announced_, false, targets());
    hold(d);
    feedback_next_ = face_for_feedback_;
    if (alternate_) {
      d += w_.gaze(v.ready_gaze());
      cue = make_cue(sim_, w_.task(), v.ready_gaze(), announced_, true, targets());
      hold(d);
    }
    return d;
  }
  // the gaze's seconds not yet on the loop's clock while its pause is held (Panel::time_s)
  double held_s = 0;
  CueTargets targets() const {
    CueTargets t;
    t.palm = w_.handover_point();
    t.face = w_.options().ready_gaze_target;
    return t;
  }
  // the action the loop is about to announce (set from the proposal)
  std::function<int(int)> announced_of = [](int) { return -1; };
  Cue cue;

 private:
  physical::PhysicalWorld& w_;
  const sim::SimWorld& sim_;
  ViewPerception& hand_;
  bool face_for_feedback_, alternate_;
  bool feedback_next_ = false;  // the next ready gaze looks back for the feedback
  int announced_ = -1;
  std::function<void(const Cue&)> held_;
  void hold(double seconds) {
    held_s = seconds;
    held_(cue);
    held_s = 0;
  }
};

class PersonHook final : public loop::Person {
 public:
  std::function<loop::PersonChoice(const user::Intent&, bool, bool)> on_instruction;
  std::function<loop::PersonChoice(int, const std::optional<task::Sign>&)> on_feedback;
  loop::PersonChoice instruction(const user::Intent& w, bool silent, bool waits) override {
    return on_instruction(w, silent, waits);
  }
  loop::PersonChoice feedback(int a, const std::optional<task::Sign>& would) override {
    return on_feedback(a, would);
  }
};

}  // namespace app::view::detail
