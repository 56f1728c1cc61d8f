// The detector model of section 4.1: rate d, and how a miss is drawn.
#include "user/noisy_oracle.h"

#include <gtest/gtest.h>

namespace {

task::Sign instruction(int g) { return {task::Sign::Kind::instruction, g, {}}; }

TEST(NoisyOracle, DetectsAtRateDAndSplitsMissesByWrongShare) {
  user::DetectorModel m;
  m.rate = 0.6;
  m.wrong_share = 0.5;
  user::NoisyOracle o(m, 4, pil::Rng(7));
  int right = 0, wrong = 0, discarded = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto d = o.perceive(instruction(1));
    if (d.discarded) {
      ++discarded;
      EXPECT_LT(d.confidence, m.threshold);
    } else if (d.sign.id == 1) {
      ++right;
      EXPECT_GE(d.confidence, m.threshold);
    } else {
      ++wrong;
      EXPECT_DOUBLE_EQ(d.confidence, 1.0);  // a wrong gesture at full confidence
      EXPECT_GE(d.sign.id, 0);
      EXPECT_LT(d.sign.id, 4);
    }
    EXPECT_GE(d.duration_s, 1.5);
    EXPECT_LE(d.duration_s, 2.5);
  }
  EXPECT_NEAR(right / double(n), 0.6, 0.015);
  EXPECT_NEAR(wrong / double(n), 0.2, 0.015);
  EXPECT_NEAR(discarded / double(n), 0.2, 0.015);
}

TEST(NoisyOracle, FeedbackMissIsTheOtherFeedbackGesture) {
  user::DetectorModel m;
  m.rate = 0.0;
  m.wrong_share = 1.0;
  user::NoisyOracle o(m, 4, pil::Rng(1));
  const auto d = o.perceive({task::Sign::Kind::feedback, 1, {}});
  EXPECT_FALSE(d.discarded);
  EXPECT_EQ(d.sign.id, 0);  // thumb_down read as thumb_up
}

TEST(NoisyOracle, PerfectDetectorKeepsTheTarget) {
  user::NoisyOracle o({}, 4, pil::Rng(1));
  task::Sign s = instruction(0);
  s.target = {task::Target::Kind::object, 3};
  EXPECT_EQ(o.perceive(s).sign, s);
}

TEST(NoisyOracle, RejectsBadModels) {
  user::DetectorModel m;
  m.rate = 1.5;
  EXPECT_THROW(user::NoisyOracle(m, 4, pil::Rng(1)), std::invalid_argument);
  m = {};
  m.time_min_s = 3.0;
  EXPECT_THROW(user::NoisyOracle(m, 4, pil::Rng(1)), std::invalid_argument);
}

}  // namespace
