// Module 3 (section 3.3): the correction example of t = 22 and gesture prediction.
#include <gtest/gtest.h>

#include "table1_replay.h"

namespace {

using pil_test::read_table1;

// replays table 1 up to (not including) row `stop`, returning the policy and task there
struct Upto {
  task::TaskVocabulary tv = task::TaskVocabulary::paper();
  const pil::Vocabulary& v = tv.vocab();
  pil_test::ScriptedChooser chooser;
  pil::PilPolicy policy{"pil2", tv.vocab(), chooser, {true, true, true}};
  task::TableAssembly task{tv, {3, 4, 2}};
  pil::State s_prev{}, s{};
  int a_t = 0;

  explicit Upto(int stop) {
    const auto rows = read_table1(std::string(PILSIM_TEST_DATA) + "/table1.tsv");
    a_t = v.find_action("open");
    for (const auto& row : rows) {
      if (!row.shown) continue;
      if (row.t >= stop) break;
      if (!row.g.empty()) {
        const int g = v.find_gesture(row.g == "give me" ? "give_me" : row.g);
        if (row.g == "pointing") {
          // legs are fetched in order, locations are location 1
          bool to_location = false;
          for (const auto& r2 : rows)
            if (r2.t >= row.t && r2.shown && r2.f_next == "ok") {
              to_location = r2.a_next == "location";
              break;
            }
          if (to_location) {
            task.point_at({task::Target::Kind::location, 1});
          } else {
            for (int i = 0; i < task.legs_total(); ++i)
              if (task.leg(i) == task::LegState::stack &&
                  !(task.place() == task::Place::object && task.place_id() == i)) {
                task.point_at({task::Target::Kind::object, i});
                break;
              }
          }
        }
        s = {g, a_t, task.hand_state()};
        policy.begin_state(s);
      }
      const int a = v.find_action(row.a_next);
      chooser.expected = a;
      if (row.f_next == "ok") {
        policy.feedback(s, a, true);
        task.apply(a);
        policy.executed(s, a);
        chooser.expected = row.g_next.empty()
                               ? -1
                               : v.find_gesture(row.g_next == "give me" ? "give_me" : row.g_next);
        policy.predict_next_gesture(s, a);
        s_prev = s;
        a_t = a;
      } else {
        policy.feedback(s, a, false);
      }
    }
  }
};

TEST(GestureCorrection, Section33ExampleAtT22GraspIsCorrectedToRelease) {
  // at t = 22 the user shows release; misdetected as grasp it would make the state
  // invalid (close cannot be done: the hand is closed and occupied). The most likely
  // gesture after s_21 = (pointing, close, occupied) and a_22 = location is release.
  Upto u(22);
  const pil::Vocabulary& v = u.v;
  ASSERT_EQ(v.action(u.a_t), "location");
  ASSERT_EQ(u.s_prev, (pil::State{v.find_gesture("pointing"), v.find_action("close"),
                                  v.find_hand_state("occupied")}));
  const int grasp = v.find_gesture("grasp");
  const pil::ActionMask allowed = u.task.allowed();
  EXPECT_FALSE(allowed.has(v.find_action("close")));
  EXPECT_TRUE(u.policy.invalid({grasp, u.a_t, u.task.hand_state()}, allowed));

  const pil::Correction c =
      u.policy.correct_gesture(grasp, u.s_prev, u.a_t, u.task.hand_state(), allowed, true);
  EXPECT_TRUE(c.invalid);
  EXPECT_TRUE(c.corrected);
  EXPECT_EQ(v.gesture(c.gesture), "release");

  // and the robot proceeds to open
  const pil::State s{c.gesture, u.a_t, u.task.hand_state()};
  u.policy.begin_state(s);
  EXPECT_EQ(v.action(u.policy.propose(s, allowed).action), "open");
}

TEST(GestureCorrection, AValidGestureStands) {
  Upto u(22);
  const int release = u.v.find_gesture("release");
  const pil::Correction c = u.policy.correct_gesture(release, u.s_prev, u.a_t, u.task.hand_state(),
                                                     u.task.allowed(), true);
  EXPECT_FALSE(c.invalid);
  EXPECT_FALSE(c.corrected);
  EXPECT_EQ(c.gesture, release);
}

TEST(GestureCorrection, InactiveWithoutAMatchingHistoryEntry) {
  // at t = 13 the step (s_12, a_13 = close) ... the state after row 16 (location) has no
  // history yet: an invalid grasp there cannot be corrected
  Upto u(17);
  const int grasp = u.v.find_gesture("grasp");
  const pil::Correction c =
      u.policy.correct_gesture(grasp, u.s_prev, u.a_t, u.task.hand_state(), u.task.allowed(), true);
  EXPECT_TRUE(c.invalid);
  EXPECT_FALSE(c.corrected);
}

TEST(GesturePrediction, Row23PredictsGraspTwoToOne) {
  // history of ((pointing, open, free), object): grasp after rows 4 and 11, pointing after
  // row 18: P(grasp) = 2/3
  Upto u(24);
  const pil::State s{u.v.find_gesture("pointing"), u.v.find_action("open"),
                     u.v.find_hand_state("free")};
  const auto p = u.policy.history().gesture_probabilities(s, u.v.find_action("object"));
  ASSERT_FALSE(p.empty());
  EXPECT_NEAR(p[u.v.find_gesture("grasp")], 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(p[u.v.find_gesture("pointing")], 1.0 / 3.0, 1e-12);
}

}  // namespace
