// The task's redundancy rule (pil-spec.md, table 1 rows 1, 5, 9, 13, 19) and effects.
#include "task/table_assembly.h"

#include <gtest/gtest.h>

#include "task/symbolic_world.h"

namespace {

task::TableAssembly paper_task(int tables = 1) {
  return task::TableAssembly(task::TaskVocabulary::paper(), {tables, 4, 2});
}
int A(const task::TableAssembly& t, const char* n) { return t.vocabulary().vocab().find_action(n); }

TEST(TableAssembly, StartsOpenFreeAtHomeAndOpenIsRedundant) {
  auto t = paper_task();
  // row 1: open is not offered, the hand is open
  EXPECT_TRUE(t.redundant(A(t, "open")));
  for (const char* a : {"close", "object", "human", "location"}) EXPECT_FALSE(t.redundant(A(t, a)));
  EXPECT_EQ(t.hand_state(), t.vocabulary().vocab().free_hand());
}

TEST(TableAssembly, RedundancyThroughOneHandover) {
  auto t = paper_task();
  t.point_at({task::Target::Kind::object, 0});
  t.apply(A(t, "object"));
  // row 5: neither object (already there) nor open
  EXPECT_TRUE(t.redundant(A(t, "object")));
  EXPECT_TRUE(t.redundant(A(t, "open")));
  const auto grasp = t.apply(A(t, "close"));
  EXPECT_TRUE(grasp.grasped);
  EXPECT_EQ(grasp.leg, 0);
  EXPECT_EQ(t.hand_state(), t.vocabulary().vocab().occupied());
  // holding: object goes to the next leg on the stack, so it is a candidate (row 14)
  EXPECT_FALSE(t.redundant(A(t, "object")));
  t.apply(A(t, "human"));
  // row 9: neither human nor close
  EXPECT_TRUE(t.redundant(A(t, "human")));
  EXPECT_TRUE(t.redundant(A(t, "close")));
  const auto give = t.apply(A(t, "open"));
  EXPECT_TRUE(give.delivered);
  EXPECT_EQ(t.legs_delivered(), 1);
}

TEST(TableAssembly, ANewlyPointedLegMakesObjectACandidateAgain) {
  // row 19: after object, a new pointing offers object first
  auto t = paper_task();
  t.point_at({task::Target::Kind::object, 0});
  t.apply(A(t, "object"));
  EXPECT_TRUE(t.redundant(A(t, "object")));
  t.point_at({task::Target::Kind::object, 2});
  EXPECT_FALSE(t.redundant(A(t, "object")));
  t.apply(A(t, "object"));
  EXPECT_EQ(t.place_id(), 2);
}

TEST(TableAssembly, LocationDeliveryAndPuttingALegBack) {
  auto t = paper_task();
  t.apply(A(t, "object"));
  t.apply(A(t, "close"));
  t.point_at({task::Target::Kind::location, 1});
  t.apply(A(t, "location"));
  // row 17: location is redundant once there
  EXPECT_TRUE(t.redundant(A(t, "location")));
  EXPECT_TRUE(t.apply(A(t, "open")).delivered);

  // opening at the stack puts the leg back, nothing delivered
  t.apply(A(t, "object"));
  t.apply(A(t, "close"));
  const int held = t.held_leg();
  ASSERT_GE(held, 0);
  t.apply(A(t, "object"));  // to the next leg, still holding
  const auto back = t.apply(A(t, "open"));
  EXPECT_TRUE(back.returned);
  EXPECT_EQ(t.leg(held), task::LegState::stack);
  EXPECT_EQ(t.legs_delivered(), 1);
}

TEST(TableAssembly, ClosingAnEmptyHandAwayFromALegGraspsNothing) {
  auto t = paper_task();
  t.apply(A(t, "human"));
  const auto e = t.apply(A(t, "close"));
  EXPECT_FALSE(e.grasped);
  EXPECT_TRUE(t.hand_closed());
  EXPECT_EQ(t.hand_state(), t.vocabulary().vocab().free_hand());
  EXPECT_FALSE(t.redundant(A(t, "open")));
}

TEST(TableAssembly, MergedActionsOfTheUserStudy) {
  task::TableAssembly t(task::TaskVocabulary::merged(), {1, 4, 2});
  const auto& v = t.vocabulary().vocab();
  const auto e = t.apply(v.find_action("object"));  // reach and close
  EXPECT_TRUE(e.grasped);
  EXPECT_TRUE(t.apply(v.find_action("human")).delivered);  // move and open
}

TEST(TableAssembly, AMergedActionIsOfferedOnlyWhenEachPartWouldBe) {
  // pil-spec.md, section 4.3's merged actions: reach-and-close needs an open hand,
  // deliver-and-open and place-and-open a closed hand holding a leg
  task::TableAssembly t(task::TaskVocabulary::merged(), {1, 4, 2});
  const auto& v = t.vocabulary().vocab();
  const int reach = v.find_action("object"), deliver = v.find_action("human"),
            place = v.find_action("location");
  // at home, hand open and empty: only reach-and-close
  EXPECT_FALSE(t.redundant(reach));
  EXPECT_TRUE(t.redundant(deliver));
  EXPECT_TRUE(t.redundant(place));
  t.apply(reach);
  // holding leg 0: reaching for the next leg would close a closed hand
  EXPECT_TRUE(t.redundant(reach));
  EXPECT_FALSE(t.redundant(deliver));
  EXPECT_FALSE(t.redundant(place));
  EXPECT_EQ(t.allowed().count(), 2);
  t.apply(place);
  // the leg is down at a location, the hand open there: placing again would open an open hand
  EXPECT_FALSE(t.redundant(reach));
  EXPECT_TRUE(t.redundant(deliver));
  EXPECT_TRUE(t.redundant(place));
}

TEST(TableAssembly, ASlippedGraspUnderMergedActionsStillLeavesACandidate) {
  // a closed, empty hand at the leg: no merged action passes part by part, so those that
  // change anything are offered rather than none
  task::TableAssembly t(task::TaskVocabulary::merged(), {1, 4, 2});
  const auto& v = t.vocabulary().vocab();
  t.apply(v.find_action("object"));
  t.slipped(0);
  EXPECT_FALSE(t.allowed().empty());
  EXPECT_TRUE(t.allowed().has(v.find_action("human")));
}

TEST(TableAssembly, DoneWhenEveryLegIsDelivered) {
  auto t = paper_task();
  for (int leg = 0; leg < 4; ++leg) {
    t.apply(A(t, "object"));
    t.apply(A(t, "close"));
    t.apply(A(t, "human"));
    t.apply(A(t, "open"));
  }
  EXPECT_TRUE(t.done());
  // nothing left to fetch: reaching for an object is redundant
  EXPECT_TRUE(t.redundant(A(t, "object")));
}

TEST(TableAssembly, TheBookFollowsWhatTheWorldSawBecomeOfALegLetGo) {
  // issue 14: a physical world says what became of the leg the hand let go at the palm;
  // the task does not decide it (section 2.1's delivery happens only when it happened)
  auto t = paper_task();
  for (const char* a : {"object", "close", "human"}) t.apply(A(t, a));
  task::Effect e = t.apply(A(t, "open"), {task::Release::Kind::on_table, "it fell beside the palm"});
  EXPECT_FALSE(e.delivered);
  EXPECT_TRUE(e.dropped);
  EXPECT_EQ(e.note, "it fell beside the palm");
  EXPECT_EQ(t.leg(0), task::LegState::stack) << "a leg to fetch again";
  EXPECT_EQ(t.held_leg(), -1);
  EXPECT_FALSE(t.hand_closed());
  EXPECT_EQ(t.object_target(), 0) << "the fallen leg is the next to fetch";
  // fetched again and lost on the floor
  for (const char* a : {"object", "close", "human"}) t.apply(A(t, a));
  e = t.apply(A(t, "open"), {task::Release::Kind::lost, "fell to the floor"});
  EXPECT_TRUE(e.dropped);
  EXPECT_EQ(t.leg(0), task::LegState::lost);
  EXPECT_EQ(t.legs_lost(), 1);
  // the next one taken: delivered, with the world's note in brackets
  for (const char* a : {"object", "close", "human"}) t.apply(A(t, a));
  e = t.apply(A(t, "open"), {task::Release::Kind::delivered, "caught at its end"});
  EXPECT_TRUE(e.delivered);
  EXPECT_EQ(e.note, "delivered leg 1 into the palm (caught at its end)");
  EXPECT_EQ(t.legs_delivered(), 1);
  // the book's own rule without a world's word (the symbolic world)
  for (const char* a : {"object", "close", "human"}) t.apply(A(t, a));
  EXPECT_TRUE(t.apply(A(t, "open")).delivered);
  // a grasp that missed: the arm no longer counts as at the leg
  t.apply(A(t, "object"));
  ASSERT_TRUE(t.redundant(A(t, "object")));
  t.lose_place();
  EXPECT_FALSE(t.redundant(A(t, "object"))) << "reaching for the leg means something again";
}

TEST(SymbolicWorld, DurationsComeFromTheTimingModel) {
  task::TimingModel tm;
  task::SymbolicWorld w(paper_task(), tm);
  const auto& v = w.task().vocabulary().vocab();
  EXPECT_DOUBLE_EQ(w.execute(v.find_action("object")).duration_s, tm.plan_s + tm.arm_s);
  EXPECT_DOUBLE_EQ(w.execute(v.find_action("close")).duration_s, tm.hand_s);
  EXPECT_DOUBLE_EQ(w.gaze(0), tm.gaze_s);
}

TEST(TaskVocabulary, RejectsTwoActionsWithOneEffect) {
  pil::Vocabulary v({"a"}, "ok", "no", {"x", "y"}, {"e", "face"}, {0, 0}, 1, {"free", "occupied"},
                    1);
  EXPECT_THROW(
      task::TaskVocabulary(
          v, {{task::Move::human, task::HandOp::none}, {task::Move::human, task::HandOp::none}}, 0),
      std::invalid_argument);
}

}  // namespace
