#include "app/view/session.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "app/factory.h"
#include "app/render_cmd.h"
#include "app/view/session_seams.h"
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
using namespace detail;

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
      dopt.pointing_threshold = sc_.camera.pointing_threshold;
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
