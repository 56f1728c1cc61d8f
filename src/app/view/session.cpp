#include "app/view/session.h"

#include <algorithm>
#include <exception>
#include <numeric>

#include "app/factory.h"
#include "perception/scene_view.h"
#include "pil/anticipation.h"
#include "pil/association_table.h"
#include "pil/chooser.h"
#include "pil/policy.h"
#include "pil/rng.h"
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

// The perception seam as the viewer wires it: the virtual hand is posed in the scene for
// every shown sign (so the window and the head camera see it), then the sign goes to the
// inner perception. Today that is the scenario's oracle (NoisyOracle); once the camera
// perception (src/perception/camera_perception) lands, making `inner` a CameraPerception
// over the same sim world is the one line that makes a keyed gesture rendered and detected
// like any other.
class ShowingPerception final : public task::Perception {
 public:
  ShowingPerception(task::Perception& inner, sim::SimWorld& sim, const task::World& world,
                    const pil::Vocabulary& v, std::uint64_t seed)
      : inner_(inner), sim_(sim), world_(world), v_(v), noise_(pil::Rng::derive(seed, "view_hand")) {
    pil::Rng r = pil::Rng::derive(seed, "view_hand_params");
    params_ = sim::draw_hand_params(r);
  }
  task::Detection perceive(const task::Sign& shown) override {
    pose(shown);
    return inner_.perceive(shown);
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
      sim_.set_user_hand_shape(sim::hand_bodies(sim::pose_gesture(req, params_, noise_)));
      shown_ = sim::gesture_name(*g);
    } catch (const std::invalid_argument&) {
      sim_.set_user_hand_shape(std::nullopt);  // a pose the hand cannot take: the palm
    }
  }
  void clear() {
    sim_.set_user_hand_shape(std::nullopt);
    shown_.clear();
  }
  const std::string& shown() const { return shown_; }

 private:
  task::Perception& inner_;
  sim::SimWorld& sim_;
  const task::World& world_;
  const pil::Vocabulary& v_;
  pil::Rng noise_;
  sim::HandParams params_;
  std::string shown_;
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

// the world as the viewer sees it: every gaze held becomes a pause with its cue; with
// alternate_face each action gaze is followed by a face gaze (its time counts into NT)
class ObservedWorld final : public task::World {
 public:
  ObservedWorld(physical::PhysicalWorld& inner, const sim::SimWorld& sim, ShowingPerception& hand,
                bool alternate, std::function<void(const Cue&)> held)
      : w_(inner), sim_(sim), hand_(hand), alternate_(alternate), held_(std::move(held)) {}
  const task::TableAssembly& task() const override { return w_.task(); }
  void point_at(const task::Target& t) override { w_.point_at(t); }
  task::ActionOutcome execute(int a) override {
    hand_.clear();  // the user's hand moves on: it stops showing the gesture
    return w_.execute(a);
  }
  double gaze(int e) override {
    const pil::Vocabulary& v = w_.task().vocabulary().vocab();
    double d = w_.gaze(e);
    const int announced = e == v.ready_gaze() ? -1 : announced_of(e);
    cue = make_cue(sim_, w_.task(), e, announced, false, targets());
    held_(cue);
    if (alternate_ && e != v.ready_gaze()) {
      d += w_.gaze(v.ready_gaze());
      cue = make_cue(sim_, w_.task(), v.ready_gaze(), announced, true, targets());
      held_(cue);
    }
    return d;
  }
  CueTargets targets() const {
    CueTargets t;
    t.palm = w_.handover_point();
    return t;
  }
  // the action the loop is about to announce (set from the proposal)
  std::function<int(int)> announced_of = [](int) { return -1; };
  Cue cue;

 private:
  physical::PhysicalWorld& w_;
  const sim::SimWorld& sim_;
  ShowingPerception& hand_;
  bool alternate_;
  std::function<void(const Cue&)> held_;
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
  std::unique_ptr<ShowingPerception> perception;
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
  plays_ = options_.person_plays;
  Impl& I = *impl_;
  I.phys = make_physical(sc_, nullptr);
  user::DetectorModel det = sc_.detector;
  det.rate = spec.detection_rate;
  const pil::Vocabulary& v = sc_.vocab.vocab();
  I.oracle = std::make_unique<user::NoisyOracle>(det, v.num_gestures(),
                                                 pil::Rng::derive(spec.seed, "detector"));
  I.perception = std::make_unique<ShowingPerception>(*I.oracle, *I.phys->sim, *I.phys->world, v,
                                                     spec.seed);
  I.user = std::make_unique<user::VirtualUser>(sc_.vocab, sc_.user,
                                               pil::Rng::derive(spec.seed, "user"));
  I.chooser = std::make_unique<pil::RngChooser>(pil::Rng::derive(spec.seed, "policy"));
  I.policy = pil::make_policy(spec.method, v, *I.chooser, sc_.user.meanings);
  I.observed = std::make_unique<ObservedPolicy>(*I.policy);
  I.world = std::make_unique<ObservedWorld>(*I.phys->world, *I.phys->sim, *I.perception,
                                            options_.alternate_face,
                                            [this](const Cue&) { pause("gaze"); });
  ObservedPolicy* pol = I.observed.get();
  I.world->announced_of = [pol, &v](int e) {
    return pol->proposal && v.gaze_of(pol->proposal->action) == e ? pol->proposal->action : -1;
  };
  I.episode = std::make_unique<loop::Episode>(sc_.vocab, *I.world, *I.perception, *I.user,
                                              *I.observed, sc_.protocol);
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
}

void Session::worker() {
  std::string error;
  loop::EpisodeResult r;
  bool stopped = false;
  try {
    r = impl_->episode->run();
  } catch (const Stop&) {
    stopped = true;
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (stopped || !error.empty()) r = impl_->episode->progress();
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
  pic.bodies = perception::to_bodies(I.phys->sim->snapshot());
  pic.head = perception::head_camera(*I.phys->sim, render::Intrinsics::from_hfov(
                                                       sc_.camera.width, sc_.camera.height,
                                                       sc_.camera.hfov_deg));
  Panel p;
  p.phase = phase;
  const loop::EpisodeResult& pr = I.episode->progress();
  p.step = static_cast<int>(pr.trace.size());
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
    p.cue = make_cue(*I.phys->sim, I.phys->world->task(), v.ready_gaze(), -1, false);
  p.hand = I.perception->shown();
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
