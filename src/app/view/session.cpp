#include "app/view/session.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "app/factory.h"
#include "app/render_cmd.h"
#include "perception/hand_draws.h"
#include "perception/camera_perception.h"
#include "perception/gesture_view.h"
#include "perception/scene_view.h"
#include "pil/anticipation.h"
#include "pil/association_table.h"
#include "pil/chooser.h"
#include "pil/policy.h"
#include "pil/rng.h"
#include "render/context.h"
#include "sim/human_hand.h"
#include "user/noisy_oracle.h"
#include "user/virtual_user.h"

namespace app::view {
namespace {

struct Stop {};  // thrown from a pause to end the episode early (quit, or max_steps reached)

// the gesture name the hand model knows for a sign
std::optional<sim::Gesture> hand_gesture(const pil::Vocabulary& v, const task::Sign& s) {
  if (s.kind == task::Sign::Kind::feedback)
    return s.id == 0 ? sim::Gesture::thumb_up : sim::Gesture::thumb_down;
  if (s.id < 0 || s.id >= v.num_gestures()) return std::nullopt;
  return sim::gesture_from_name(v.gesture(s.id));
}

}  // namespace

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
  }
  void set_oracle(task::Perception* p) { oracle_ = p; }
  void set_camera(perception::CameraPerception* c) {
    camera_ = c;
    if (c) scene_ = c->user().scene;  // kept once the worker's camera perception is gone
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

struct Session::Impl {
  std::unique_ptr<Physical> phys;
  std::unique_ptr<user::NoisyOracle> oracle;
  // the camera perception's detector (loaded by the constructor: a bad model fails at once)
  // and its options; the CameraPerception itself and its renderer live on the worker thread
  std::unique_ptr<vision::GestureDetector> detector;
  perception::CameraPerceptionOptions camera_options;
  std::uint64_t seed = 1;
  std::unique_ptr<ViewPerception> perception;
  std::unique_ptr<user::VirtualUser> user;
  std::unique_ptr<pil::RngChooser> chooser;
  std::unique_ptr<pil::Policy> policy;
  std::unique_ptr<ObservedPolicy> observed;
  std::unique_ptr<ObservedWorld> world;
  std::unique_ptr<loop::Episode> episode;
  PersonHook person;
  int rows = 0;
};

Session::Session(const Scenario& sc, SessionOptions o)
    : sc_(sc), options_(std::move(o)), impl_(std::make_unique<Impl>()) {
  EpisodeSpec spec = default_spec(sc_);
  if (!options_.method.empty()) {
    if (!pil::is_known_method(options_.method))
      throw InputError("--method: unknown method '" + options_.method + "'");
    spec.method = options_.method;
  }
  if (options_.seed) spec.seed = *options_.seed;
  if (options_.detection_rate) spec.detection_rate = *options_.detection_rate;
  perception_ = options_.perception.empty() ? sc_.perception : options_.perception;
  if (perception_ != "oracle" && perception_ != "camera")
    throw InputError("--perception: expected oracle or camera, got '" + perception_ + "'");
  const bool camera = perception_ == "camera";
  plays_ = options_.person_plays;
  Impl& I = *impl_;
  I.seed = spec.seed;
  I.phys = make_physical(sc_, nullptr, camera, spec.seed);
  user::DetectorModel det = sc_.detector;
  det.rate = spec.detection_rate;
  const pil::Vocabulary& v = sc_.vocab.vocab();
  I.perception = std::make_unique<ViewPerception>(*I.phys->sim, *I.phys->world, v, spec.seed);
  if (camera) {
    // what CameraPerception's constructor would refuse, refused here before a window opens
    for (int g = 0; g < v.num_gestures(); ++g) {
      const auto h = vision::gesture_from_name(v.gesture(g));
      if (!h || *h < 0 || *h == vision::kThumbUp || *h == vision::kThumbDown)
        throw InputError(sc_.file + ": /vocabulary: gesture '" + v.gesture(g) +
                         "' has no hand pose the camera can see; the camera perception shows "
                         "pointing, give_me, grasp and release");
    }
    try {
      vision::DetectorOptions dopt;
      dopt.confidence_threshold = sc_.camera.threshold;
      dopt.table_height = I.phys->sim->scene().table_height;
      dopt.face_W = I.phys->sim->scene().user_face;
      I.detector = std::make_unique<vision::GestureDetector>(
          vision::GestureDetector::load(detector_model(sc_), dopt));
    } catch (const vision::ModelError& e) {
      throw InputError(e.what());
    }
    I.camera_options.K = intrinsics(sc_);
    I.camera_options.time_min_s = sc_.detector.time_min_s;
    I.camera_options.time_max_s = sc_.detector.time_max_s;
    I.camera_options.sensor = sc_.camera.sensor;
  } else {
    I.oracle = std::make_unique<user::NoisyOracle>(det, v.num_gestures(),
                                                   pil::Rng::derive(spec.seed, "detector"));
    I.perception->set_oracle(I.oracle.get());
  }
  // as run_episode: with the camera the head looks back at the user for every feedback window
  loop::EpisodeConfig protocol = sc_.protocol;
  protocol.face_for_feedback = sc_.face_for_feedback.value_or(camera);
  I.user = std::make_unique<user::VirtualUser>(sc_.vocab, sc_.user,
                                               pil::Rng::derive(spec.seed, "user"));
  I.chooser = std::make_unique<pil::RngChooser>(pil::Rng::derive(spec.seed, "policy"));
  I.policy = pil::make_policy(spec.method, v, *I.chooser, sc_.user.meanings);
  I.observed = std::make_unique<ObservedPolicy>(*I.policy);
  I.world = std::make_unique<ObservedWorld>(*I.phys->world, *I.phys->sim, *I.perception,
                                            protocol.face_for_feedback, options_.alternate_face,
                                            [this](const Cue&) { pause("gaze"); });
  ObservedPolicy* pol = I.observed.get();
  I.world->announced_of = [pol, &v](int e) {
    return pol->proposal && v.gaze_of(pol->proposal->action) == e ? pol->proposal->action : -1;
  };
  I.episode = std::make_unique<loop::Episode>(sc_.vocab, *I.world, *I.perception, *I.user,
                                              *I.observed, protocol);
  I.person.on_instruction = [this, &v](const user::Intent& w, bool silent, bool waits) {
    std::string sug = silent ? std::string("silence") : v.gesture(w.sign.id);
    if (waits) sug = v.gesture(w.sign.id) + " (the robot waits for a gesture)";
    return wait_person("instruction", sug, waits, &w);
  };
  I.person.on_feedback = [this](int, const std::optional<task::Sign>& would) {
    const std::string sug = !would ? "silence" : would->id == 0 ? "thumb_up" : "thumb_down";
    return wait_person("feedback", sug, false, nullptr);
  };
  I.episode->set_person(&I.person);
  I.episode->set_observer([this](int step, const std::string& phase) {
    impl_->rows = step;
    if (phase == "gaze") return;  // the world's decorator paused when the gaze was held
    pause(phase);
    if (phase == "end" && options_.max_steps > 0 && step >= options_.max_steps) throw Stop{};
  });
  // the first picture, before the worker starts
  publish("start");
}

Session::~Session() {
  {
    std::lock_guard lk(m_);
    quit_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Session::start() {
  {
    std::lock_guard lk(m_);
    if (run_ != Run::not_started) return;
    run_ = Run::running;
  }
  thread_ = std::thread([this] { worker(); });
  wait_idle();
  std::exception_ptr e;
  {
    std::lock_guard lk(m_);
    e = setup_error_;
  }
  if (e) std::rethrow_exception(e);
}

void Session::worker() {
  Impl& I = *impl_;
  std::string error;
  loop::EpisodeResult r;
  bool stopped = false;
  // the camera perception renders on this thread: its own headless context (the window's GL
  // context stays current on the UI thread; a context is current on one thread at a time)
  // and its own renderer, made and destroyed here
  std::unique_ptr<render::HeadlessContext> context;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<perception::CameraPerception> camera;
  if (I.detector) {
    try {
      context = render::HeadlessContext::create();
      renderer = std::make_unique<render::Renderer>(asset_root());
      camera = std::make_unique<perception::CameraPerception>(
          sc_.vocab, *I.phys->world, *I.phys->sim, *renderer, *I.detector,
          pil::Rng::derive(I.seed, "camera"), I.camera_options);
      physical::PhysicalWorld* w = I.phys->world.get();
      perception::CameraPerception* eyes = camera.get();
      w->set_palm_eyes([eyes](const Eigen::Vector3d& held, const Eigen::Vector3d& expected) {
        return eyes->locate_palm(held, expected);
      });
      ViewPerception* vp = I.perception.get();
      camera->on_view([vp](const perception::GestureView& view, const vision::HandDetection& d) {
        vp->saw(view, d);
      });
      I.perception->set_camera(camera.get());
    } catch (const std::exception& e) {
      error = std::string("the camera perception: ") + e.what();
      std::lock_guard lk(m_);
      setup_error_ = std::current_exception();
    }
  }
  if (error.empty()) {
    try {
      r = I.episode->run();
    } catch (const Stop&) {
      stopped = true;
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  I.perception->set_camera(nullptr);
  I.phys->world->set_palm_eyes(nullptr);
  camera.reset();
  renderer.reset();  // while its context is current
  context.reset();
  if (stopped || !error.empty()) r = I.episode->progress();
  bool quit;
  {
    std::lock_guard lk(m_);
    quit = quit_;
  }
  if (!quit) {
    pil::Knowledge k = impl_->policy->knowledge();
    publish("done");
    std::lock_guard lk(m_);
    result_ = r;
    learnt_ = std::move(k);
    panel_.finished = true;
    panel_.completed = r.completed;
    panel_.stop_reason = stopped && r.stop_reason.empty()
                             ? "stopped after " + std::to_string(r.trace.size()) + " steps"
                             : r.stop_reason;
    panel_.error = error;
  }
  std::lock_guard lk(m_);
  run_ = Run::finished;
  cv_.notify_all();
}

void Session::publish(const std::string& phase) {
  // worker side (or before the worker starts): everything read here belongs to the worker
  Impl& I = *impl_;
  const pil::Vocabulary& v = sc_.vocab.vocab();
  Picture pic;
  // the camera perception's hand is drawn as the camera saw it: with the sleeved arm and the
  // shirt's colour
  const ViewPerception& vp = *I.perception;
  pic.bodies = vp.scene() && vp.posed()
                   ? perception::gesture_bodies(*I.phys->sim, vp.posed()->hand, *vp.scene())
                   : perception::to_bodies(I.phys->sim->snapshot());
  pic.head = perception::head_camera(*I.phys->sim, render::Intrinsics::from_hfov(
                                                       sc_.camera.width, sc_.camera.height,
                                                       sc_.camera.hfov_deg));
  Panel p;
  p.phase = phase;
  const loop::EpisodeResult& pr = I.episode->progress();
  p.step = static_cast<int>(pr.trace.size());
  p.time_s = I.episode->now() + (I.world ? I.world->held_s : 0.0);
  p.counters = pr.counters;
  p.counters.legs_total = I.phys->world->task().legs_total();
  p.counters.legs_delivered = I.phys->world->task().legs_delivered();
  p.counters.legs_lost = I.phys->world->task().legs_lost();
  const std::size_t n = std::min<std::size_t>(pr.trace.size(), 12);
  p.recent.assign(pr.trace.end() - static_cast<std::ptrdiff_t>(n), pr.trace.end());
  const ObservedPolicy& pol = *I.observed;
  p.state = pol.state;
  p.prediction = pol.prediction;
  const pil::Knowledge k = I.policy->knowledge();
  p.table = k.table;
  if (pol.state) {
    pil::AssociationTable T(v.num_gestures(), v.num_actions(), v.num_hand_states());
    for (const auto& c : k.table) T.set_raw(c.g, c.a, c.h, c.a_next, c.count, c.ok);
    const std::vector<double> P = T.probabilities(*pol.state);
    const std::vector<double> q = pil::anticipate(T, *pol.state);
    const bool same = pol.proposal.has_value();
    p.have_proposal = same;
    if (same) p.module = pol.proposal->module;
    for (int a = 0; a < v.num_actions(); ++a) {
      Candidate c;
      c.action = a;
      c.p = P[a];
      c.q = q[a];
      c.score = same && a < static_cast<int>(pol.proposal->scores.size())
                    ? pol.proposal->scores[a]
                    : P[a];
      c.candidate = pol.cands.has(a) && !pol.rejected.has(a);
      c.rejected = pol.rejected.has(a);
      c.chosen = same && pol.proposal->action == a;
      p.candidates.push_back(c);
    }
    std::stable_sort(p.candidates.begin(), p.candidates.end(),
                     [](const Candidate& x, const Candidate& y) {
                       if (x.chosen != y.chosen) return x.chosen;
                       if (x.candidate != y.candidate) return x.candidate;
                       return x.score > y.score;
                     });
  }
  p.cue = I.world->cue;
  if (!p.cue.valid && phase == "start")
    p.cue = make_cue(*I.phys->sim, I.phys->world->task(), v.ready_gaze(), -1, false,
                     I.world->targets());
  p.hand = vp.shown();
  p.perception = perception_;
  p.seen = vp.seen;
  p.task = I.phys->world->task().describe();
  std::lock_guard lk(m_);
  p.pauses = publishes_++;
  p.waiting = waiting_;
  p.suggestion = panel_.suggestion;
  panel_ = std::move(p);
  picture_ = std::move(pic);
}

void Session::pause(const std::string& phase) {
  publish(phase);
  std::unique_lock lk(m_);
  run_ = Run::at_pause;
  token_ = false;
  cv_.notify_all();
  cv_.wait(lk, [&] { return token_ || quit_; });
  if (quit_) throw Stop{};
  token_ = false;
  run_ = Run::running;
}

loop::PersonChoice Session::wait_person(const std::string& kind, const std::string& suggestion,
                                        bool robot_waits, const user::Intent* want) {
  auto take = [&](std::unique_lock<std::mutex>&) -> std::optional<loop::PersonChoice> {
    auto& slot = kind == "instruction" ? pending_instruction_ : pending_feedback_;
    if (slot) {
      auto c = *slot;
      slot.reset();
      return c;
    }
    if (pending_any_) {
      loop::PersonChoice c;
      c.kind = *pending_any_;
      pending_any_.reset();
      return c;
    }
    return std::nullopt;
  };
  std::optional<loop::PersonChoice> got;
  {
    std::unique_lock lk(m_);
    got = take(lk);
    if (!got && !plays_) return {};  // the virtual user's choice stands
  }
  if (!got) {
    {
      std::lock_guard lk(m_);
      waiting_ = kind;
      panel_.suggestion = suggestion;
    }
    publish("waiting");
    std::unique_lock lk(m_);
    run_ = Run::waiting;
    cv_.notify_all();
    cv_.wait(lk, [&] { return quit_ || (got = take(lk)).has_value() || !plays_; });
    if (quit_) throw Stop{};
    waiting_.clear();
    panel_.waiting.clear();
    run_ = Run::running;
    if (!got) return {};
  }
  // a keyed instruction gesture: pointing gets its target from the task
  if (got->kind == loop::PersonChoice::Kind::sign && kind == "instruction" && want) {
    const pil::Vocabulary& v = sc_.vocab.vocab();
    task::Sign& s = got->sign;
    s.kind = task::Sign::Kind::instruction;
    s.target = {};
    if (v.gesture(s.id) == "pointing") {
      const task::TableAssembly& t = impl_->phys->world->task();
      if (want->sign.id == s.id && want->sign.target.kind != task::Target::Kind::none)
        s.target = want->sign.target;  // where the virtual user would point
      else if (t.hand_state() == v.occupied())
        s.target = {task::Target::Kind::location, t.location_target()};
      else if (t.next_stack_leg() >= 0)
        s.target = {task::Target::Kind::object, t.next_stack_leg()};
    }
  }
  if (got->kind == loop::PersonChoice::Kind::silence && robot_waits) return {};
  return *got;
}

void Session::release() {
  std::lock_guard lk(m_);
  if (run_ != Run::at_pause) return;
  token_ = true;
  cv_.notify_all();
}

bool Session::idle() const {
  std::lock_guard lk(m_);
  if (run_ == Run::at_pause) return !token_;
  if (run_ == Run::waiting) {
    const auto& slot = waiting_ == "instruction" ? pending_instruction_ : pending_feedback_;
    return !slot && !pending_any_ && plays_;
  }
  return run_ == Run::finished || run_ == Run::not_started;
}

void Session::wait_idle() {
  std::unique_lock lk(m_);
  cv_.wait(lk, [&] {
    if (run_ == Run::at_pause) return !token_;
    if (run_ == Run::waiting) {
      const auto& slot = waiting_ == "instruction" ? pending_instruction_ : pending_feedback_;
      return !slot && !pending_any_ && plays_;
    }
    return run_ == Run::finished || run_ == Run::not_started;
  });
}

bool Session::at_pause() const {
  std::lock_guard lk(m_);
  return run_ == Run::at_pause;
}

bool Session::finished() const {
  std::lock_guard lk(m_);
  return run_ == Run::finished;
}

void Session::key_instruction(int gesture) {
  std::lock_guard lk(m_);
  loop::PersonChoice c;
  c.kind = loop::PersonChoice::Kind::sign;
  c.sign.kind = task::Sign::Kind::instruction;
  c.sign.id = gesture;
  pending_instruction_ = c;
  cv_.notify_all();
}

void Session::key_feedback(int f) {
  std::lock_guard lk(m_);
  loop::PersonChoice c;
  c.kind = loop::PersonChoice::Kind::sign;
  c.sign.kind = task::Sign::Kind::feedback;
  c.sign.id = f;
  pending_feedback_ = c;
  cv_.notify_all();
}

void Session::key_silence() {
  std::lock_guard lk(m_);
  pending_any_ = loop::PersonChoice::Kind::silence;
  cv_.notify_all();
}

void Session::key_pass() {
  std::lock_guard lk(m_);
  pending_any_ = loop::PersonChoice::Kind::pass;
  cv_.notify_all();
}

void Session::set_person_plays(bool on) {
  std::lock_guard lk(m_);
  plays_ = on;
  cv_.notify_all();
}

bool Session::person_plays() const {
  std::lock_guard lk(m_);
  return plays_;
}

std::string Session::pending() const {
  std::lock_guard lk(m_);
  const pil::Vocabulary& v = sc_.vocab.vocab();
  std::string s;
  if (pending_instruction_) s += v.gesture(pending_instruction_->sign.id);
  if (pending_feedback_) {
    if (!s.empty()) s += ", ";
    s += pending_feedback_->sign.id == 0 ? "thumb_up" : "thumb_down";
  }
  if (pending_any_) {
    if (!s.empty()) s += ", ";
    s += *pending_any_ == loop::PersonChoice::Kind::silence ? "silence" : "virtual user";
  }
  return s;
}

Panel Session::panel() const {
  std::lock_guard lk(m_);
  return panel_;
}

Picture Session::picture() const {
  std::lock_guard lk(m_);
  return picture_;
}

loop::EpisodeResult Session::result() const {
  std::lock_guard lk(m_);
  return result_;
}

pil::Knowledge Session::learnt() const {
  std::lock_guard lk(m_);
  return learnt_;
}

}  // namespace app::view
