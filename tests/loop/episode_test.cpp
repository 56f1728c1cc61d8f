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
  EXPECT_EQ(c.robot_actions(), c.manipulations + c.action_gazes);
  // a face gaze at the start and after every executed action, apart from the action gazes
  EXPECT_GE(c.face_gazes, c.manipulations + 1);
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
  // pil1 only where the user's experience says the robot would not predict right
  Config s;
  const auto reactive = run(s, "reactive", 4);
  const auto pil1 = run(s, "pil1", 4);
  EXPECT_EQ(reactive.counters.instruction_gestures, reactive.counters.manipulations);
  EXPECT_EQ(reactive.counters.predictions_used, 0);
  EXPECT_GT(pil1.counters.predictions_used, 20);
  EXPECT_LT(pil1.counters.instruction_gestures, reactive.counters.instruction_gestures / 2);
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
