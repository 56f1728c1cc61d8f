// The virtual user: its meanings, its plan per leg, its feedback habits, its busy periods.
#include "user/virtual_user.h"

#include <gtest/gtest.h>

namespace {

const task::TaskVocabulary kTV = task::TaskVocabulary::paper();
int A(const char* n) { return kTV.vocab().find_action(n); }
int G(const char* n) { return kTV.vocab().find_gesture(n); }

TEST(VirtualUser, AsksForEachStepOfAPalmDeliveryWithThePapersGestures) {
  user::UserProfile p;
  p.plan = {user::Delivery::palm};
  user::VirtualUser u(kTV, p, pil::Rng(1));
  task::TableAssembly t(kTV, {1, 4, 2});
  const char* want[][2] = {
      {"object", "pointing"}, {"close", "grasp"}, {"human", "give_me"}, {"open", "release"}};
  for (auto& w : want) {
    const auto it = u.intent(t);
    EXPECT_EQ(it.action, A(w[0]));
    EXPECT_EQ(it.sign.id, G(w[1]));
    t.apply(it.action);
  }
  EXPECT_EQ(t.legs_delivered(), 1);
}

TEST(VirtualUser, PointsAtTheLegAndAtALocation) {
  user::UserProfile p;
  p.plan = {user::Delivery::location};
  user::VirtualUser u(kTV, p, pil::Rng(1));
  task::TableAssembly t(kTV, {1, 4, 2});
  auto it = u.intent(t);
  EXPECT_EQ(it.sign.target, (task::Target{task::Target::Kind::object, 0}));
  t.apply(A("object"));
  t.apply(A("close"));
  it = u.intent(t);
  EXPECT_EQ(it.action, A("location"));
  EXPECT_EQ(it.sign.id, G("pointing"));
  EXPECT_EQ(it.sign.target.kind, task::Target::Kind::location);
}

TEST(VirtualUser, ACustomMeaningIsUsed) {
  // a user who says "grasp" for give me, and "give_me" for grasp
  user::UserProfile p;
  p.meanings = user::paper_meanings(kTV);
  std::swap(p.meanings[G("grasp")], p.meanings[G("give_me")]);
  p.plan = {user::Delivery::palm};
  user::VirtualUser u(kTV, p, pil::Rng(1));
  task::TableAssembly t(kTV, {1, 4, 2});
  t.apply(A("object"));
  EXPECT_EQ(u.intent(t).sign.id, G("give_me"));  // asks to close with give_me
  t.apply(A("close"));
  EXPECT_EQ(u.intent(t).sign.id, G("grasp"));  // asks for the handover with grasp
}

TEST(VirtualUser, RecoversFromAWrongExecution) {
  // the robot went to the user with an empty hand: the user asks for the object again
  user::VirtualUser u(kTV, {}, pil::Rng(1));
  task::TableAssembly t(kTV, {1, 4, 2});
  t.apply(A("human"));
  EXPECT_EQ(u.intent(t).action, A("object"));
  t.apply(A("close"));  // an empty hand closed: open it first
  EXPECT_EQ(u.intent(t).action, A("open"));
}

TEST(VirtualUser, AUserWhoseLegCouldNotBePutDownAsksForThePalmInstead) {
  // issue 14: the world could not carry out the move to a location (the spot is taken): the
  // user asks for the other delivery, and the other way round
  user::UserProfile p;
  p.plan = {user::Delivery::location};
  user::VirtualUser u(kTV, p, pil::Rng(1));
  task::TableAssembly t(kTV, {1, 4, 2});
  t.apply(A("object"));
  t.apply(A("close"));
  EXPECT_EQ(u.intent(t).action, A("location"));
  u.observe_failed(A("location"), t);
  EXPECT_EQ(u.intent(t).action, A("human"));
  u.observe_failed(A("human"), t);
  EXPECT_EQ(u.intent(t).action, A("location"));
  // a failure with nothing held changes no plan
  task::TableAssembly empty(kTV, {1, 4, 2});
  u.observe_failed(A("object"), empty);
  EXPECT_EQ(u.intent(empty).action, A("object"));
}

TEST(VirtualUser, FeedbackHabits) {
  user::UserProfile p;
  p.thumb_up_when_right = 0.0;
  p.thumb_down_when_wrong = 1.0;
  user::VirtualUser u(kTV, p, pil::Rng(1));
  task::TableAssembly t(kTV, {1, 4, 2});
  const auto it = u.intent(t);
  EXPECT_FALSE(u.feedback_for(it.action, it).has_value());  // right: silence (ok)
  const auto no = u.feedback_for(A("human"), it);
  ASSERT_TRUE(no.has_value());
  EXPECT_EQ(no->id, 1);  // wrong: thumb_down

  p.thumb_up_when_right = 1.0;
  user::VirtualUser v(kTV, p, pil::Rng(1));
  const auto yes = v.feedback_for(it.action, it);
  ASSERT_TRUE(yes.has_value());
  EXPECT_EQ(yes->id, 0);
}

TEST(VirtualUser, AtAGoingOnGazeSpeaksUpOnlyWhenTheAnnouncedActionIsNotWanted) {
  // pil-spec.md, "The ready window": the user stops a wrong proposal by showing its gesture
  // (table 1, row 13 after row 12) or with thumb_down; lets a right one go on
  user::UserProfile p;
  user::VirtualUser u(kTV, p, pil::Rng(1));
  task::TableAssembly t(kTV, {1, 4, 2});
  auto it = u.intent(t);  // object, by pointing
  EXPECT_FALSE(u.speaks_up(it.action, it, t));
  EXPECT_TRUE(u.speaks_up(A("human"), it, t));
  EXPECT_EQ(it.action, A("object"));  // the intent stands

  p.gesture_when_wrong = 0.0;  // stops it with thumb_down instead
  user::VirtualUser quiet(kTV, p, pil::Rng(1));
  EXPECT_FALSE(quiet.speaks_up(A("human"), it, t));

  p.trust = 0.0;  // shows its planned gesture even when the robot is right (section 5)
  user::VirtualUser doubter(kTV, p, pil::Rng(1));
  EXPECT_TRUE(doubter.speaks_up(it.action, it, t));
}

TEST(VirtualUser, TheDeviationHabitChangesTheDeliveryAtAGoingOnGaze) {
  user::UserProfile p;
  p.plan = {user::Delivery::palm};
  p.deviation_prob = 1.0;
  user::VirtualUser u(kTV, p, pil::Rng(1));
  task::TableAssembly t(kTV, {1, 4, 2});
  t.apply(A("object"));
  t.apply(A("close"));
  auto it = u.intent(t);
  ASSERT_EQ(it.action, A("human"));
  // the robot announces the palm, as the user wanted; the user changes its mind once
  EXPECT_TRUE(u.speaks_up(A("human"), it, t));
  EXPECT_EQ(it.action, A("location"));
  EXPECT_EQ(it.sign.id, G("pointing"));
  EXPECT_FALSE(u.speaks_up(A("location"), it, t));  // at most once per leg
}

TEST(VirtualUser, BusyAfterEachDelivery) {
  user::UserProfile p;
  p.busy_after_delivery = 2;
  user::VirtualUser u(kTV, p, pil::Rng(1));
  EXPECT_FALSE(u.busy_now());
  task::Effect delivered;
  delivered.delivered = true;
  u.observe_executed(delivered);
  EXPECT_TRUE(u.busy_now());
  EXPECT_TRUE(u.busy_now());
  EXPECT_FALSE(u.busy_now());
}

TEST(VirtualUser, PalmProbabilityIsHonoured) {
  user::UserProfile p;
  p.palm_prob = 0.25;
  user::VirtualUser u(kTV, p, pil::Rng(3));
  int palm = 0;
  for (int leg = 0; leg < 4000; ++leg) palm += u.plan_for(leg) == user::Delivery::palm;
  EXPECT_NEAR(palm / 4000.0, 0.25, 0.03);
}

TEST(VirtualUser, RejectsAMeaningsMapThatCannotAskForAStep) {
  user::UserProfile p;
  p.meanings = user::paper_meanings(kTV);
  p.meanings[G("release")].clear();  // nobody asks for open
  EXPECT_THROW(user::VirtualUser(kTV, p, pil::Rng(1)), std::invalid_argument);
}

}  // namespace
