#include "loop/episode.h"

#include "loop/trace.h"

namespace loop {

const char* source_name(Source s) {
  switch (s) {
    case Source::shown:
      return "shown";
    case Source::predicted:
      return "predicted";
    case Source::corrected:
      return "corrected";
  }
  return "?";
}

Episode::Episode(const task::TaskVocabulary& vocab, task::World& world,
                 task::Perception& perception, user::VirtualUser& user, pil::Policy& policy,
                 EpisodeConfig config)
    : vocab_(vocab),
      world_(world),
      perception_(perception),
      user_(user),
      policy_(policy),
      config_(config) {}

TimelineEvent* Episode::event(double start_s, const char* what) {
  if (!timeline_) return nullptr;
  return &timeline_->add(static_cast<int>(result_.trace.size()) + 1, start_s, now(), what);
}

void Episode::gaze_event(double start_s, int gaze, int announces) {
  if (TimelineEvent* e = event(start_s, "gaze")) {
    e->fields = {{"gaze", json_string(vocab_.vocab().gaze(gaze))},
                 {"announces", announces >= 0 ? json_string(vocab_.vocab().action(announces))
                                              : std::string("null")}};
  }
}

std::optional<task::Detection> Episode::show(const task::Sign& sign) {
  Counters& c = result_.counters;
  const bool instruction = sign.kind == task::Sign::Kind::instruction;
  if (instruction && sign.id >= static_cast<int>(c.instruction_signs.size()))
    c.instruction_signs.resize(sign.id + 1, {0, 0});
  std::array<int, 2> unnamed{};  // an instruction sign without a gesture counts nowhere
  std::array<int, 2>& per_class = !instruction  ? c.feedback_signs[sign.id == 0 ? 0 : 1]
                                  : sign.id < 0 ? unnamed
                                                : c.instruction_signs[sign.id];
  for (int attempt = 0; attempt < config_.max_repeats; ++attempt) {
    ++per_class[0];
    if (instruction)
      ++c.instruction_gestures;
    else
      ++c.feedback_gestures;
    const bool fb = sign.kind == task::Sign::Kind::feedback;
    const std::string shown = fb ? (sign.id == 0 ? vocab_.vocab().ok_gesture() : vocab_.vocab().not_ok_gesture())
                                  : vocab_.vocab().gesture(sign.id);
    const double t0 = now();
    if (TimelineEvent* e = event(t0, "gesture"))
      e->fields = {{"kind", json_string(fb ? "feedback" : "instruction")},
                   {"shown", json_string(shown)}};
    if (sign.kind == task::Sign::Kind::instruction && user_.shows_unseen()) {
      // outside the camera's view or too brief (section 4.3): nothing is detected; the user
      // sees no reaction and shows it again once the window has passed
      ++c.unseen_gestures;
      c.wait_s += config_.ready_window_s;
      DetectedSign u;
      u.unseen = true;
      detected_.push_back(u);
      if (TimelineEvent* e = event(t0, "detection"))
        e->fields = {{"shown", json_string(shown)}, {"detected", json_string("unseen")}};
      continue;
    }
    if (timeline_) timeline_->begin_call();
    const task::Detection d = perception_.perceive(sign);
    if (timeline_) timeline_->end_call();
    c.ie_s += d.duration_s;
    detected_.push_back({d.discarded, false, d.sign.kind, d.sign.id, d.confidence});
    if (TimelineEvent* e = event(t0, "detection"))
      e->fields = {{"shown", json_string(shown)},
                   {"detected", json_string(detected_label(detected_.back(), vocab_.vocab()))},
                   {"as_shown", json_bool(!d.discarded && d.sign.id == sign.id &&
                                          d.sign.kind == sign.kind)}};
    if (d.discarded) {
      ++c.discarded;
      continue;
    }
    if (d.sign.id != sign.id || d.sign.kind != sign.kind)
      ++c.misdetections;
    else
      ++c.detected_correctly, ++per_class[1];
    return d;
  }
  return std::nullopt;
}

void Episode::face_gaze() {
  const double t0 = now();
  result_.counters.nt_s += world_.gaze(vocab_.vocab().ready_gaze());
  ++result_.counters.face_gazes;
  gaze_event(t0, vocab_.vocab().ready_gaze(), -1);
}

void Episode::record(TraceRow& row) {
  row.detected = std::move(detected_);
  detected_.clear();
  row.start_s = row_start_;
  row.end_s = row_start_ = now();
  if (TimelineEvent* e = event(row.end_s, "outcome")) {
    const auto starts = [&](const char* p) { return row.note.rfind(p, 0) == 0; };
    const char* what = !result_.stop_reason.empty() ? "stopped"
                       : starts("failed: ")          ? "failed"
                       : starts("interrupted by ")   ? "interrupted"
                       : !row.ok                     ? "rejected"
                                                     : "executed";
    e->fields = {{"outcome", json_string(what)},
                 {"action", json_string(vocab_.vocab().action(row.action))},
                 {"note", json_string(row.note)}};
  }
  result_.trace.push_back(row);
  if (observer_) observer_(static_cast<int>(result_.trace.size()), "end");
}

Episode::Admitted Episode::admit(const task::Detection& det, int& doubted) {
  Admitted out;
  out.gesture = det.sign.id;
  pil::Correction corr{out.gesture, false, false};
  if (out.gesture != doubted)
    corr = policy_.correct_gesture(out.gesture, s_prev_.value_or(pil::State{}), a_t_, h_t_,
                                   world_.task().allowed(), s_prev_.has_value());
  doubted = -1;
  if (corr.invalid && !corr.corrected) {
    // an invalid state the robot cannot correct: it looks at the user and waits; the same
    // gesture shown again stands
    ++result_.counters.invalid_uncorrected;
    doubted = out.gesture;
    out.stands = false;
    return out;
  }
  if (corr.corrected) {
    out.gesture = corr.gesture;
    out.source = Source::corrected;
    ++result_.counters.corrections;
  } else if (det.sign.target.kind != task::Target::Kind::none) {
    world_.point_at(det.sign.target);
  }
  return out;
}

bool Episode::goes_on() const {
  // module 3 (pil-spec.md, "The ready window"): a proactive robot with a predicted gesture
  // whose state has a known action does not gaze at the face; it goes on
  return policy_.proactive() && prediction_ &&
         policy_.knows(pil::State{*prediction_, a_t_, h_t_}) && !world_.task().allowed().empty();
}

EpisodeResult Episode::run() {
  result_ = {};
  Counters& c = result_.counters;
  const pil::Vocabulary& v = vocab_.vocab();

  // start: hand open and free at home, a_0 = open (section 2.2); the robot looks up, ready
  a_t_ = vocab_.initial_action();
  h_t_ = world_.task().hand_state();
  s_prev_.reset();
  prediction_.reset();
  wall_s_ = row_start_ = 0.0;
  if (timeline_) timeline_->add(0, 0.0, 0.0, "start");
  if (observer_) observer_(0, "start");
  face_gaze();

  std::optional<std::pair<pil::State, int>> pending_rejection;  // a rejected predicted step
  bool going_on = false;  // the last execution left a usable prediction: no face gaze
  int doubted = -1;       // a gesture just found invalid and not corrected
  int t = 0;
  int windows = 0;
  int failures_in_a_row = 0;

  while (!world_.task().done()) {
    if (t >= config_.max_rows || ++windows > 4 * config_.max_rows) {
      result_.stop_reason = "cut off after " + std::to_string(t) + " announced actions";
      break;
    }

    // ---- which gesture is in force? ----
    user::Intent want = user_.intent(world_.task());
    if (want.action < 0 || want.sign.id < 0) {
      result_.stop_reason = "the user has no gesture for the next step";
      break;
    }
    const bool busy = user_.busy_now();
    pil::State s;
    Source source = Source::shown;
    if (going_on) {
      // module 3: go on as if the predicted gesture had been shown (section 3.3)
      s = {*prediction_, a_t_, h_t_};
      source = Source::predicted;
      ++c.predictions_used;
    } else {
      // the robot gazed at the face and waits; a busy user shows its gesture when it is free
      if (busy) {
        const double b0 = now();
        c.wait_s += user_.busy_s();
        if (TimelineEvent* e = event(b0, "wait")) e->fields = {{"for", json_string("busy user")}};
      }
      if (person_) {
        const PersonChoice pc = person_->instruction(want, false, true);
        if (pc.kind == PersonChoice::Kind::sign) want.sign = pc.sign;
      }
      const auto det = show(want.sign);
      if (!det) {
        result_.stop_reason =
            "a gesture was not detected after " + std::to_string(config_.max_repeats) + " attempts";
        break;
      }
      const Admitted adm = admit(*det, doubted);
      if (!adm.stands) {
        face_gaze();
        continue;
      }
      s = {adm.gesture, a_t_, h_t_};
      source = adm.source;
      policy_.begin_state(s);
    }
    going_on = false;

    // ---- announce candidates until one is accepted ----
    pil::ActionMask rejected;
    if (pending_rejection && source != Source::predicted && pending_rejection->first == s) {
      // the user showed the gesture the robot had predicted: its rejection holds here too
      policy_.feedback(s, pending_rejection->second, false);
      rejected.set(pending_rejection->second);
    }
    pending_rejection.reset();

    bool waits = false;  // the robot ends the step looking at the user, waiting
    while (true) {
      const pil::ActionMask allowed = world_.task().allowed();
      pil::ActionMask cands = allowed.without(rejected);
      if (cands.empty()) {
        // every candidate was rejected once: start the round again (pil-spec.md)
        rejected = {};
        cands = allowed;
      }
      if (cands.empty() || t >= config_.max_rows) break;

      const pil::Proposal prop = policy_.propose(s, cands);
      TraceRow row;
      row.t = ++t;
      row.s = s;
      row.action = prop.action;
      row.gaze = v.gaze_of(prop.action);
      row.module = prop.module;
      row.source = source;
      row.went_on = source == Source::predicted;  // before a confirming gesture makes it shown
      row.meant_gesture = want.sign.id;

      // the gaze announces the action (section 2.1); the user answers or stays silent
      const double g0 = now();
      c.nt_s += world_.gaze(row.gaze);
      ++c.action_gazes;
      gaze_event(g0, row.gaze, prop.action);
      if (observer_) observer_(static_cast<int>(result_.trace.size()) + 1, "gaze");
      if (config_.face_for_feedback) {
        // the robot looks back at the user for the feedback window (the paper's section 5
        // suggestion; a camera has to see the thumb): a face gaze, counted as one
        face_gaze();
        if (observer_) observer_(static_cast<int>(result_.trace.size()) + 1, "feedback");
      }

      if (source == Source::predicted) {
        // the robot went on by itself: a user who wants something else (or does not trust
        // it) shows its gesture during this gaze, and the gesture stands
        bool speak = !busy && user_.speaks_up(prop.action, want, world_.task());
        row.meant_gesture = want.sign.id;
        if (person_) {
          const PersonChoice pc = person_->instruction(want, !speak, false);
          if (pc.kind == PersonChoice::Kind::silence) speak = false;
          if (pc.kind == PersonChoice::Kind::sign) speak = true, want.sign = pc.sign;
        }
        if (speak) {
          const auto det = show(want.sign);
          if (!det) {
            result_.stop_reason = "a gesture was not detected after " +
                                  std::to_string(config_.max_repeats) + " attempts";
            record(row);
            break;
          }
          const Admitted adm = admit(*det, doubted);
          if (!adm.stands || adm.gesture != s.g) {
            // another gesture: the predicted proposal is dropped (no feedback on a state
            // the user never showed) and the robot takes up the gesture shown
            ++c.predictions_rejected;
            row.note = "interrupted by " + v.gesture(det->sign.id);
            record(row);
            if (!adm.stands) {
              waits = true;
              break;
            }
            s = {adm.gesture, a_t_, h_t_};
            source = adm.source;
            policy_.begin_state(s);
            rejected = {};
            continue;
          }
          // the gesture the robot predicted: the state is the user's, the proposal stands
          source = adm.source;
          row.source = source;
          policy_.begin_state(s);
        }
      }

      bool ok = true;
      // (a busy user does not speak up, but it sees a wrong announcement and stops it)
      std::optional<task::Sign> fb = user_.feedback_for(prop.action, want);
      if (person_) {
        const PersonChoice pc = person_->feedback(prop.action, fb);
        if (pc.kind == PersonChoice::Kind::silence) fb.reset();
        if (pc.kind == PersonChoice::Kind::sign) fb = pc.sign;
      }
      const double f0 = now();
      if (fb) {
        row.shown_feedback = fb->id;
        const auto det = show(*fb);
        if (!det) {
          result_.stop_reason = "feedback was not detected after " +
                                std::to_string(config_.max_repeats) + " attempts";
          record(row);
          break;
        }
        ok = det->sign.id == 0;
      } else {
        c.wait_s += config_.feedback_window_s;  // no feedback counts as ok
      }
      row.ok = ok;
      if (TimelineEvent* e = event(f0, "feedback"))
        e->fields = {{"f", json_string(ok ? "ok" : "not_ok")},
                     {"shown", json_string(!fb ? std::string("none") : fb->id == 0 ? v.ok_gesture() : v.not_ok_gesture())}};

      if (!ok) {
        record(row);
        if (source == Source::predicted) {
          // a wrong prediction: drop it, look at the user and wait for the gesture
          ++c.predictions_rejected;
          pending_rejection = {s, prop.action};
          waits = true;
          break;
        }
        policy_.feedback(s, prop.action, false);  // complement feedback, eq. 4
        rejected.set(prop.action);
        continue;
      }

      if (source == Source::predicted) policy_.begin_state(s);
      policy_.feedback(s, prop.action, true);  // eq. 3
      const int lost_before = world_.task().legs_lost();
      const double x0 = now();
      if (timeline_) timeline_->begin_call();
      const task::ActionOutcome out = world_.execute(prop.action);
      if (timeline_) timeline_->end_call();
      c.nt_s += out.duration_s;
      wall_s_ += out.wall_s;
      if (TimelineEvent* e = event(x0, "action"))
        e->fields = {{"action", json_string(v.action(prop.action))},
                     {"failed", json_bool(out.failed)},
                     {"note", json_string(out.failed ? out.message : out.effect.note)}};
      if (out.failed) {
        // the world could not do it: the robot stops, looks at the user, waits (its gaze
        // tells the user); a failure that gave a leg up as lost is the end of that leg's
        // trouble, not one more in a row
        ++c.world_failures;
        row.note = "failed: " + out.message;
        record(row);
        user_.observe_failed(prop.action, world_.task());
        if (world_.task().legs_lost() > lost_before) failures_in_a_row = 0;
        if (world_.task().done()) break;
        if (world_.task().legs_lost() == lost_before &&
            ++failures_in_a_row >= config_.max_world_failures) {
          result_.stop_reason = "the world could not carry out " +
                                std::to_string(failures_in_a_row) +
                                " actions in a row; the last, " + v.action(prop.action) + ": " +
                                out.message;
          break;
        }
        waits = true;
        break;
      }
      failures_in_a_row = 0;
      ++c.manipulations;
      // a naive user shows its next gesture while the robot is still busy (section 4.3):
      // counted, not acted on
      if (user_.gestures_early()) ++c.instruction_gestures, ++c.early_gestures;
      policy_.executed(s, prop.action);
      user_.observe_executed(out.effect);
      s_prev_ = s;
      a_t_ = prop.action;
      h_t_ = world_.task().hand_state();
      prediction_ = policy_.predict_next_gesture(s, prop.action);
      row.predicted = prediction_;
      row.note = out.effect.note;
      record(row);
      going_on = goes_on();
      waits = !going_on;
      break;
    }
    if (!result_.stop_reason.empty()) break;
    if (waits) face_gaze();
  }

  policy_.end_episode();
  c.legs_total = world_.task().legs_total();
  c.legs_delivered = world_.task().legs_delivered();
  c.legs_lost = world_.task().legs_lost();
  result_.completed = c.legs_delivered == c.legs_total;
  if (!result_.completed && result_.stop_reason.empty() && c.legs_lost > 0)
    result_.stop_reason = std::to_string(c.legs_lost) + " legs lost (fell or out of reach)";
  if (TimelineEvent* e = event(now(), "end"))
    e->fields = {{"completed", json_bool(result_.completed)},
                 {"legs_delivered", std::to_string(c.legs_delivered)},
                 {"stop_reason", json_string(result_.stop_reason)}};
  return result_;
}

}  // namespace loop
