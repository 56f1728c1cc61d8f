#include "loop/episode.h"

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

std::optional<task::Detection> Episode::show(const task::Sign& sign) {
  Counters& c = result_.counters;
  for (int attempt = 0; attempt < config_.max_repeats; ++attempt) {
    if (sign.kind == task::Sign::Kind::instruction)
      ++c.instruction_gestures;
    else
      ++c.feedback_gestures;
    const task::Detection d = perception_.perceive(sign);
    c.ie_s += d.duration_s;
    detected_.push_back({d.discarded, d.sign.kind, d.sign.id, d.confidence});
    if (d.discarded) {
      ++c.discarded;
      continue;
    }
    if (d.sign.id != sign.id || d.sign.kind != sign.kind)
      ++c.misdetections;
    else
      ++c.detected_correctly;
    return d;
  }
  return std::nullopt;
}

void Episode::face_gaze() {
  result_.counters.nt_s += world_.gaze(vocab_.vocab().ready_gaze());
  ++result_.counters.face_gazes;
}

void Episode::record(TraceRow& row) {
  row.detected = std::move(detected_);
  detected_.clear();
  result_.trace.push_back(row);
  if (observer_) observer_(static_cast<int>(result_.trace.size()), "end");
}

EpisodeResult Episode::run() {
  result_ = {};
  Counters& c = result_.counters;
  const pil::Vocabulary& v = vocab_.vocab();

  // start: hand open and free at home, a_0 = open (section 2.2); the robot looks up, ready
  int a_t = vocab_.initial_action();
  int h_t = world_.task().hand_state();
  if (observer_) observer_(0, "start");
  face_gaze();

  std::optional<pil::State> s_prev;  // s_{t-1} of the last executed step
  std::optional<int> prediction;     // g_{t+1} predicted after the last execution
  std::optional<std::pair<pil::State, int>> pending_rejection;  // a rejected predicted step
  bool robot_waits = false;  // after a rejected prediction: wait for a gesture
  int doubted = -1;          // a gesture just found invalid and not corrected
  int t = 0;
  int windows = 0;
  int failures_in_a_row = 0;

  while (!world_.task().done()) {
    if (t >= config_.max_rows || ++windows > 4 * config_.max_rows) {
      result_.stop_reason = "cut off after " + std::to_string(t) + " announced actions";
      break;
    }

    // ---- the ready window: which gesture is in force? ----
    user::Intent want = user_.intent(world_.task());
    if (want.action < 0 || want.sign.id < 0) {
      result_.stop_reason = "the user has no gesture for the next step";
      break;
    }
    const bool busy = user_.busy_now();
    bool silent = busy || user_.relies_on_robot(want, world_.task());
    if (person_) {  // a person in the loop overrides the virtual user
      const PersonChoice pc = person_->instruction(want, silent, false);
      if (pc.kind == PersonChoice::Kind::silence) silent = true;
      if (pc.kind == PersonChoice::Kind::sign) silent = false, want.sign = pc.sign;
    }

    pil::State s;
    Source source = Source::shown;
    bool predicted = false;
    if (silent && !robot_waits && prediction && policy_.proactive()) {
      // module 3: go on as if the predicted gesture had been shown, if its state is known
      const pil::State sp{*prediction, a_t, h_t};
      if (policy_.knows(sp) && !world_.task().allowed().empty()) {
        s = sp;
        source = Source::predicted;
        c.wait_s += config_.ready_window_s;  // the window passed without a gesture
        predicted = true;
        ++c.predictions_used;
      }
    }
    if (!predicted) {
      // the robot waits; a silent user shows its gesture once the window has passed
      if (silent) c.wait_s += busy ? user_.busy_s() : config_.ready_window_s;
      if (silent && person_) {
        const PersonChoice pc = person_->instruction(want, true, true);
        if (pc.kind == PersonChoice::Kind::sign) want.sign = pc.sign;
      }
      const auto det = show(want.sign);
      if (!det) {
        result_.stop_reason =
            "a gesture was not detected after " + std::to_string(config_.max_repeats) + " attempts";
        break;
      }
      int g = det->sign.id;
      pil::Correction corr{g, false, false};
      if (g != doubted)
        corr = policy_.correct_gesture(g, s_prev.value_or(pil::State{}), a_t, h_t,
                                       world_.task().allowed(), s_prev.has_value());
      doubted = -1;
      if (corr.invalid && !corr.corrected) {
        // an invalid state the robot cannot correct: it looks at the user and waits; the
        // same gesture shown again stands
        ++c.invalid_uncorrected;
        doubted = g;
        robot_waits = true;
        face_gaze();
        continue;
      }
      if (corr.corrected) {
        g = corr.gesture;
        source = Source::corrected;
        ++c.corrections;
      } else if (det->sign.target.kind != task::Target::Kind::none) {
        world_.point_at(det->sign.target);
      }
      s = {g, a_t, h_t};
      policy_.begin_state(s);
      user_.settled(want.sign.id);
    }
    robot_waits = false;

    // ---- announce candidates until one is accepted ----
    pil::ActionMask rejected;
    if (pending_rejection && !predicted && pending_rejection->first == s) {
      // the user showed the gesture the robot had predicted: its rejection holds here too
      policy_.feedback(s, pending_rejection->second, false);
      rejected.set(pending_rejection->second);
    }
    pending_rejection.reset();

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
      row.meant_gesture = want.sign.id;

      // the gaze announces the action (section 2.1); the user answers or stays silent
      c.nt_s += world_.gaze(row.gaze);
      ++c.action_gazes;
      if (observer_) observer_(static_cast<int>(result_.trace.size()) + 1, "gaze");
      bool ok = true;
      if (config_.face_for_feedback) {
        // the robot looks back at the user for the feedback window (the paper's section 5
        // suggestion; a camera has to see the thumb): a face gaze, counted as one
        face_gaze();
        if (observer_) observer_(static_cast<int>(result_.trace.size()) + 1, "feedback");
      }
      std::optional<task::Sign> fb = user_.feedback_for(prop.action, want);
      if (person_) {
        const PersonChoice pc = person_->feedback(prop.action, fb);
        if (pc.kind == PersonChoice::Kind::silence) fb.reset();
        if (pc.kind == PersonChoice::Kind::sign) fb = pc.sign;
      }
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

      if (!ok) {
        record(row);
        if (predicted) {
          // a wrong prediction: drop it, look at the user and wait for the gesture
          ++c.predictions_rejected;
          pending_rejection = {s, prop.action};
          robot_waits = true;
          face_gaze();
          break;
        }
        policy_.feedback(s, prop.action, false);  // complement feedback, eq. 4
        rejected.set(prop.action);
        continue;
      }

      if (predicted) {
        policy_.begin_state(s);
        user_.settled(want.sign.id);
      }
      policy_.feedback(s, prop.action, true);  // eq. 3
      const task::ActionOutcome out = world_.execute(prop.action);
      c.nt_s += out.duration_s;
      if (out.failed) {
        // the world could not do it: the robot stops, looks at the user, waits
        ++c.world_failures;
        row.note = "failed: " + out.message;
        record(row);
        if (++failures_in_a_row >= config_.max_world_failures) {
          result_.stop_reason = "the world could not carry out " +
                                std::to_string(failures_in_a_row) +
                                " actions in a row; the last, " + v.action(prop.action) + ": " +
                                out.message;
          break;
        }
        robot_waits = true;
        face_gaze();
        break;
      }
      failures_in_a_row = 0;
      ++c.manipulations;
      policy_.executed(s, prop.action);
      user_.observe_executed(prop.action, a_t, h_t, out.effect);
      s_prev = s;
      a_t = prop.action;
      h_t = world_.task().hand_state();
      prediction = policy_.predict_next_gesture(s, prop.action);
      row.predicted = prediction;
      row.note = out.effect.note;
      record(row);
      face_gaze();
      break;
    }
    if (!result_.stop_reason.empty()) break;
  }

  policy_.end_episode();
  c.legs_total = world_.task().legs_total();
  c.legs_delivered = world_.task().legs_delivered();
  c.legs_lost = world_.task().legs_lost();
  result_.completed = c.legs_delivered == c.legs_total;
  if (!result_.completed && result_.stop_reason.empty() && c.legs_lost > 0)
    result_.stop_reason = std::to_string(c.legs_lost) + " legs lost (fell or out of reach)";
  return result_;
}

}  // namespace loop
