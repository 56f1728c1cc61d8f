// One episode of the protocol (pil-spec.md) through the seams, with the counters of
// section 4.1.
#include "loop/episode.h"

#include <gtest/gtest.h>

#include <sstream>

#include "loop/trace.h"
#include "pil/policy.h"
#include "task/symbolic_world.h"
#include "user/noisy_oracle.h"

namespace {

struct Config {
  task::TaskVocabulary tv = task::TaskVocabulary::paper();
  user::UserProfile profile;
  user::DetectorModel det;
  task::TaskLayout layout{3, 4, 2};
  loop::EpisodeConfig config;
};

loop::EpisodeResult run(const Config& s, const std::string& method, std::uint64_t seed) {
  task::SymbolicWorld world(task::TableAssembly(s.tv, s.layout), {});
  user::NoisyOracle oracle(s.det, s.tv.vocab().num_gestures(), pil::Rng::derive(seed, "detector"));
  user::VirtualUser person(s.tv, s.profile, pil::Rng::derive(seed, "user"));
  pil::RngChooser chooser(pil::Rng::derive(seed, "policy"));
  auto meanings = s.profile.meanings.empty() ? user::paper_meanings(s.tv) : s.profile.meanings;
  auto policy = pil::make_policy(method, s.tv.vocab(), chooser, meanings);
  loop::Episode ep(s.tv, world, oracle, person, *policy, s.config);
  return ep.run();
}

// the same episode with a timeline (loop/timeline.h)
loop::EpisodeResult run_timed(const Config& s, const std::string& method, std::uint64_t seed,
                              loop::Timeline& timeline) {
  task::SymbolicWorld world(task::TableAssembly(s.tv, s.layout), {});
  user::NoisyOracle oracle(s.det, s.tv.vocab().num_gestures(), pil::Rng::derive(seed, "detector"));
  user::VirtualUser person(s.tv, s.profile, pil::Rng::derive(seed, "user"));
  pil::RngChooser chooser(pil::Rng::derive(seed, "policy"));
  auto policy = pil::make_policy(method, s.tv.vocab(), chooser, user::paper_meanings(s.tv));
  loop::Episode ep(s.tv, world, oracle, person, *policy, s.config);
  ep.set_timeline(&timeline);
  return ep.run();
}

std::string tsv(const loop::EpisodeResult& r, const pil::Vocabulary& v) {
  std::ostringstream o;
  loop::write_trace_tsv(o, r.trace, v);
  return o.str();
}

TEST(Episode, EveryMethodDeliversAllTwelveLegsAtEveryPaperRate) {
  for (double d : {0.6, 0.8, 1.0})
    for (const auto& m : pil::paper_methods())
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        Config s;
        s.det.rate = d;
        const auto r = run(s, m, seed);
        EXPECT_TRUE(r.completed) << m << " d=" << d << " seed " << seed << ": " << r.stop_reason;
        EXPECT_EQ(r.counters.legs_delivered, 12);
      }
}

TEST(Episode, CountersAgreeWithTheTrace) {
  Config s;
  s.det.rate = 0.8;
  const auto r = run(s, "pil2", 5);
  const auto& c = r.counters;
  // one action gaze per announced candidate
  EXPECT_EQ(c.action_gazes, static_cast<int>(r.trace.size()));
  int executed = 0, shown_feedback = 0;
  for (const auto& row : r.trace) {
    executed += row.ok && row.note.rfind("failed", 0) != 0;
    shown_feedback += row.shown_feedback >= 0;
  }
  EXPECT_EQ(c.manipulations, executed);
  // feedback gestures: every shown one, plus the repeats of discarded detections
  EXPECT_GE(c.feedback_gestures, shown_feedback);
  EXPECT_EQ(c.gestures(), c.instruction_gestures + c.feedback_gestures);
  // section 4.1: manipulations plus every gaze of E, face included (section 2.2)
  EXPECT_EQ(c.robot_actions(), c.manipulations + c.action_gazes + c.face_gazes);
  EXPECT_GE(c.face_gazes, 1);  // the start
  // IE from 1.5-2.5 s per detection
  EXPECT_GE(c.ie_s, 1.5 * c.gestures());
  EXPECT_LE(c.ie_s, 2.5 * c.gestures());
  EXPECT_GT(c.nt_s, 0.0);
  EXPECT_NEAR(c.rad(), c.ie_s / (c.ie_s + c.nt_s), 1e-12);  // equation 8
}

TEST(Episode, SameSeedGivesAByteIdenticalTraceAndAnotherSeedDoesNot) {
  Config s;
  s.det.rate = 0.6;
  const std::string a = tsv(run(s, "pil2", 11), s.tv.vocab());
  const std::string b = tsv(run(s, "pil2", 11), s.tv.vocab());
  const std::string c = tsv(run(s, "pil2", 12), s.tv.vocab());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Episode, PredictionSavesInstructionGesturesOverReactive) {
  // with a perfect detector the reactive robot needs an instruction for every action,
  // pil1 only where it has no usable prediction or its announcement is not the wanted one
  Config s;
  const auto reactive = run(s, "reactive", 4);
  const auto pil1 = run(s, "pil1", 4);
  EXPECT_EQ(reactive.counters.instruction_gestures, reactive.counters.manipulations);
  EXPECT_EQ(reactive.counters.predictions_used, 0);
  EXPECT_GT(pil1.counters.predictions_used, 20);
  EXPECT_LT(pil1.counters.instruction_gestures, reactive.counters.instruction_gestures / 2);
}

// the face gazes the trace implies: one at the start, one after each executed row that the
// robot did not go on from, one after each predicted proposal stopped by thumb_down
int face_gazes_implied(const loop::EpisodeResult& r) {
  int n = 1;
  for (size_t i = 0; i + 1 < r.trace.size(); ++i) {
    const auto& row = r.trace[i];
    const bool executed = row.ok && row.note.rfind("failed", 0) != 0;
    if (executed && r.trace[i + 1].source != loop::Source::predicted) ++n;
    if (!row.ok && row.source == loop::Source::predicted && row.note.rfind("interrupted", 0) != 0)
      ++n;
  }
  return n;
}

TEST(Episode, TheReactiveRobotGazesAtTheFaceAfterEveryActionTheProactiveOneGoesOn) {
  // section 4.3: the reactive robot "always performs a face gaze after each manipulation
  // action and waits"; the proactive one "begins to act independently" (pil-spec.md)
  Config s;
  const auto reactive = run(s, "reactive", 4);
  EXPECT_EQ(reactive.counters.face_gazes, reactive.counters.manipulations + 1);
  for (const char* m : {"pil1", "pil2", "oracle"}) {
    const auto r = run(s, m, 4);
    SCOPED_TRACE(m);
    EXPECT_TRUE(r.completed);
    EXPECT_GT(r.counters.predictions_used, 20);
    // every predicted row follows an executed one, with no face gaze in between
    for (size_t i = 0; i < r.trace.size(); ++i)
      if (r.trace[i].source == loop::Source::predicted) {
        ASSERT_GT(i, 0u);
        EXPECT_TRUE(r.trace[i - 1].ok && r.trace[i - 1].predicted.has_value()) << "row " << i;
      }
    const int implied = face_gazes_implied(r);
    EXPECT_TRUE(r.counters.face_gazes == implied || r.counters.face_gazes == implied + 1)
        << r.counters.face_gazes << " face gazes, the trace implies " << implied;
    EXPECT_LT(r.counters.face_gazes, r.counters.manipulations / 2);
    EXPECT_LT(r.counters.robot_actions(), reactive.counters.robot_actions());
  }
}

TEST(Episode, AGestureShownDuringTheGoingOnGazeStands) {
  // table 1, rows 12-13: the robot goes on from a wrong prediction (give_me) and the user,
  // who wants the leg at a location, points during that gaze: the state is the pointing,
  // the same a_t and h_t, and no face gaze comes between
  Config s;
  s.profile.plan = {user::Delivery::palm, user::Delivery::location};
  int interrupted = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto r = run(s, "pil2", seed);
    EXPECT_TRUE(r.completed);
    for (size_t i = 0; i + 1 < r.trace.size(); ++i) {
      const auto& row = r.trace[i];
      if (row.note.rfind("interrupted by ", 0) != 0) continue;
      ++interrupted;
      EXPECT_EQ(row.source, loop::Source::predicted);
      EXPECT_FALSE(row.ok);
      EXPECT_EQ(row.shown_feedback, -1);  // no thumb_down: the gesture did it
      const auto& next = r.trace[i + 1];
      EXPECT_NE(next.source, loop::Source::predicted);
      EXPECT_NE(next.s.g, row.s.g);
      EXPECT_EQ(next.s.a, row.s.a);
      EXPECT_EQ(next.s.h, row.s.h);
    }
    const int implied = face_gazes_implied(r);
    EXPECT_TRUE(r.counters.face_gazes == implied || r.counters.face_gazes == implied + 1);
  }
  EXPECT_GT(interrupted, 0);
}

TEST(Episode, AUserWhoAnswersAWrongGoingOnWithThumbDownMakesTheRobotWait) {
  Config s;
  s.profile.plan = {user::Delivery::palm, user::Delivery::location};
  s.profile.gesture_when_wrong = 0.0;
  const auto r = run(s, "pil2", 2);
  EXPECT_TRUE(r.completed);
  int stopped = 0;
  for (const auto& row : r.trace) {
    EXPECT_EQ(row.note.rfind("interrupted", 0), std::string::npos);
    if (row.source == loop::Source::predicted && !row.ok) {
      ++stopped;
      EXPECT_EQ(row.shown_feedback, 1);  // thumb_down
    }
  }
  EXPECT_GT(stopped, 0);
  EXPECT_EQ(r.counters.predictions_rejected, stopped);
  const int implied = face_gazes_implied(r);
  EXPECT_TRUE(r.counters.face_gazes == implied || r.counters.face_gazes == implied + 1);
}

TEST(Episode, NaiveUsersGestureUnseenAndWhileTheRobotIsBusy) {
  // section 4.3: gestures shown out of view or too briefly are shown again; gestures shown
  // while the robot is busy are counted and not acted on
  Config plain;  // a user whose choices need no draws: a fixed plan, no thumb_up
  plain.profile.plan = {user::Delivery::palm, user::Delivery::location};
  plain.profile.thumb_up_when_right = 0.0;
  Config s = plain;
  s.profile.unseen_prob = 0.3;
  s.profile.early_gesture_prob = 0.5;
  const auto base = run(plain, "reactive", 6);
  const auto r = run(s, "reactive", 6);
  EXPECT_TRUE(r.completed);
  EXPECT_GT(r.counters.unseen_gestures, 0);
  EXPECT_GT(r.counters.early_gestures, 0);
  int unseen_in_trace = 0;
  for (const auto& row : r.trace)
    for (const auto& d : row.detected) unseen_in_trace += d.unseen;
  EXPECT_EQ(unseen_in_trace, r.counters.unseen_gestures);
  // neither changes what the reactive robot does, only what the user pays
  EXPECT_EQ(r.counters.manipulations, base.counters.manipulations);
  EXPECT_EQ(r.counters.instruction_gestures, base.counters.instruction_gestures +
                                                 r.counters.unseen_gestures +
                                                 r.counters.early_gestures);
}

TEST(Episode, OracleWithAPerfectDetectorAnnouncesAlmostOnlyRightActions) {
  // it knows the meanings: the only wrong announcements come from pointing, which means both
  // object and location
  Config s;
  s.profile.plan = {user::Delivery::palm};
  const auto r = run(s, "oracle", 1);
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.counters.manipulations, 48);
  EXPECT_LE(r.counters.action_gazes, 48 + 2);
}

TEST(Episode, ABusyUserStopsAWrongProposalWithThumbDown) {
  // palm and location alternate, the user is always busy after a delivery: the robot goes
  // on from its prediction and is stopped where it predicted the other delivery
  Config s;
  s.profile.plan = {user::Delivery::palm, user::Delivery::location};
  s.profile.busy_prob = 1.0;
  const auto r = run(s, "pil2", 3);
  EXPECT_TRUE(r.completed);
  EXPECT_GT(r.counters.predictions_used, 0);
  EXPECT_GT(r.counters.predictions_rejected, 0);
  bool rejected_prediction_row = false;
  for (const auto& row : r.trace)
    if (row.source == loop::Source::predicted && !row.ok) rejected_prediction_row = true;
  EXPECT_TRUE(rejected_prediction_row);
}

TEST(Episode, CorrectionHappensUnderANoisyDetector) {
  Config s;
  s.det.rate = 0.6;
  s.det.wrong_share = 1.0;
  int corrections = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
    corrections += run(s, "pil1", seed).counters.corrections;
  EXPECT_GT(corrections, 0);
  int reactive = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
    reactive += run(s, "reactive", seed).counters.corrections;
  EXPECT_EQ(reactive, 0);
}

TEST(Episode, AHopelessDetectorIsCutOffAndReported) {
  Config s;
  s.det.rate = 0.0;
  s.det.wrong_share = 0.0;  // every detection discarded
  s.config.max_repeats = 5;
  const auto r = run(s, "pil2", 1);
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.stop_reason.find("not detected"), std::string::npos);
  EXPECT_EQ(r.counters.instruction_gestures, 5);
}

}  // namespace

// issue 19: one timeline. The rows tile the episode's simulated time (IE + NT + the windows
// waited through); every event names its row and lies within it, the events are listed as
// they end, and the counters can be read off the events. The same seed gives the same bytes.
TEST(Timeline, RowsTileTheEpisodeAndEveryEventLiesInItsRow) {
  Config s;
  s.det.rate = 0.7;
  s.profile.unseen_prob = 0.1;
  s.profile.busy_prob = 0.1;
  loop::Timeline tl;
  const auto r = run_timed(s, "pil2", 11, tl);
  ASSERT_TRUE(r.completed) << r.stop_reason;
  const auto& c = r.counters;
  const auto& ev = tl.events();
  ASSERT_GE(ev.size(), 3u);
  EXPECT_EQ(ev.front().event, "start");
  EXPECT_EQ(ev.back().event, "end");
  EXPECT_NEAR(ev.back().end_s, c.ie_s + c.nt_s + c.wait_s, 1e-9);  // no wall clock here
  double prev_end = 0.0;
  for (const auto& row : r.trace) {
    EXPECT_DOUBLE_EQ(row.start_s, prev_end) << "row " << row.t;
    EXPECT_GE(row.end_s, row.start_s);
    prev_end = row.end_s;
  }
  int gazes = 0, gestures = 0, detections = 0, actions = 0, outcomes = 0, not_as_shown = 0;
  double last_end = 0.0;
  for (const auto& e : ev) {
    EXPECT_LE(e.start_s, e.end_s) << e.event;
    EXPECT_GE(e.end_s, last_end - 1e-12) << e.event << " listed before an event that ended later";
    last_end = e.end_s;
    if (e.row >= 1 && e.row <= static_cast<int>(r.trace.size())) {
      const loop::TraceRow& row = r.trace[e.row - 1];
      EXPECT_GE(e.start_s, row.start_s - 1e-9) << e.event << " of row " << e.row;
      EXPECT_LE(e.end_s, row.end_s + 1e-9) << e.event << " of row " << e.row;
    }
    gazes += e.event == "gaze";
    gestures += e.event == "gesture";
    detections += e.event == "detection";
    actions += e.event == "action";
    outcomes += e.event == "outcome";
    for (const auto& [k, v] : e.fields)
      if (k == "as_shown" && v == "false") ++not_as_shown;
  }
  EXPECT_EQ(gazes, c.action_gazes + c.face_gazes);
  EXPECT_EQ(gestures, c.gestures() - c.early_gestures);
  EXPECT_EQ(detections, gestures);
  EXPECT_EQ(not_as_shown, c.misdetections + c.discarded);
  EXPECT_EQ(actions, c.manipulations + c.world_failures);
  EXPECT_EQ(outcomes, static_cast<int>(r.trace.size()));
  EXPECT_GT(c.unseen_gestures + c.misdetections, 0) << "the test should see a miss";

  // replays byte for byte
  loop::Timeline again;
  const auto r2 = run_timed(s, "pil2", 11, again);
  std::ostringstream a, b;
  loop::write_timeline_jsonl(a, tl.events());
  loop::write_timeline_jsonl(b, again.events());
  EXPECT_EQ(a.str(), b.str());
  EXPECT_EQ(tsv(r, s.tv.vocab()), tsv(r2, s.tv.vocab()));
}

// images written during a detection or an action are listed with that event; others (the
// observer's, after a gaze or a row) with the last event
TEST(Timeline, ImagesGoWithTheirEvent) {
  loop::Timeline tl;
  tl.add(0, 0, 0, "start");
  tl.images({"a.png"});
  tl.begin_call();
  tl.images({"seen.png"});
  tl.end_call();
  tl.add(1, 0, 1, "detection");
  tl.images({"b.png"});
  ASSERT_EQ(tl.events().size(), 2u);
  EXPECT_EQ(tl.events()[0].images, std::vector<std::string>{"a.png"});
  EXPECT_EQ(tl.events()[1].images, (std::vector<std::string>{"seen.png", "b.png"}));
  std::ostringstream o;
  loop::TimelineEvent& e = tl.add(1, 1, 2, "outcome");
  e.fields = {{"note", loop::json_string("say \"hi\"\n")}};
  loop::write_timeline_jsonl(o, {e});
  EXPECT_EQ(o.str(), "{\"row\": 1, \"start_s\": 1.000000, \"end_s\": 2.000000, \"event\": "
                     "\"outcome\", \"note\": \"say \\\"hi\\\"\\u000a\", \"images\": []}\n");
}
