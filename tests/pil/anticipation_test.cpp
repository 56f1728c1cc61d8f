// Module 2 (section 3.2, equations 5 to 7) on a table T worked by hand.
#include "pil/anticipation.h"

#include <gtest/gtest.h>

namespace {

const pil::Vocabulary kV = pil::Vocabulary::paper();
int A(const char* n) { return kV.find_action(n); }
int G(const char* n) { return kV.find_gesture(n); }
int H(const char* n) { return kV.find_hand_state(n); }

// T by hand:
//   (grasp,   object, free)     -> close 3, open 1
//   (grasp,   location, occupied) -> open 2
//   (release, object, free)     -> location 1, human 1
pil::AssociationTable hand_table() {
  pil::AssociationTable T(4, 5, 2);
  T.set_raw(G("grasp"), A("object"), H("free"), A("close"), 3, 3);
  T.set_raw(G("grasp"), A("object"), H("free"), A("open"), 1, 0);
  T.set_raw(G("grasp"), A("location"), H("occupied"), A("open"), 2, 2);
  T.set_raw(G("release"), A("object"), H("free"), A("location"), 1, 1);
  T.set_raw(G("release"), A("object"), H("free"), A("human"), 1, 0);
  return T;
}

TEST(Anticipation, SingleAttributeConditionalsOfEquation5) {
  const auto T = hand_table();
  const pil::State s{G("grasp"), A("object"), H("occupied")};
  // P(a | g = grasp): rows 1 and 2: close 3, open 1 + 2 = 3, of 6
  auto p = pil::conditional(T, s, true, false, false);
  EXPECT_DOUBLE_EQ(p[A("close")], 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(p[A("open")], 3.0 / 6.0);
  // P(a | a_t = object): rows 1 and 3: close 3, open 1, location 1, human 1, of 6
  p = pil::conditional(T, s, false, true, false);
  EXPECT_DOUBLE_EQ(p[A("close")], 0.5);
  EXPECT_DOUBLE_EQ(p[A("human")], 1.0 / 6.0);
  // P(a | h = occupied): row 2 only: open 2 of 2
  p = pil::conditional(T, s, false, false, true);
  EXPECT_DOUBLE_EQ(p[A("open")], 1.0);
}

TEST(Anticipation, PairConditionalsOfEquation6AndUniformWithoutRows) {
  const auto T = hand_table();
  const pil::State s{G("grasp"), A("object"), H("occupied")};
  // (g, a) = (grasp, object): row 1: close 3/4, open 1/4
  auto p = pil::conditional(T, s, true, true, false);
  EXPECT_DOUBLE_EQ(p[A("close")], 0.75);
  // (a, h) = (object, occupied): no rows: uniform 1/|A|
  p = pil::conditional(T, s, false, true, true);
  for (double x : p) EXPECT_DOUBLE_EQ(x, 0.2);
}

TEST(Anticipation, ScoreIsTheMaximumOverSinglesAndPairsOfEquation7) {
  const auto T = hand_table();
  const pil::State s{G("grasp"), A("object"), H("occupied")};
  const auto q = pil::anticipate(T, s);
  // close: max(3/6 (g), 1/2 (a), 0 (h), 3/4 (g,a), 0 (g,h: row 2), 0.2 (a,h: none)) = 0.75
  EXPECT_DOUBLE_EQ(q[A("close")], 0.75);
  // open: max(3/6, 1/6, 1 (h = occupied), ...) = 1
  EXPECT_DOUBLE_EQ(q[A("open")], 1.0);
  // object: never seen: only the uniform 0.2 of the pairs without rows
  EXPECT_DOUBLE_EQ(q[A("object")], 0.2);
  // human: max(0, 1/6, 0, 0, .2, .2) = 0.2
  EXPECT_DOUBLE_EQ(q[A("human")], 0.2);
}

TEST(Anticipation, NeverUsesAllThreeAttributes) {
  // a T whose only row is the state itself: with all three attributes the score would be
  // P(a | s) = 1 for close; the singles and pairs see the same row, so close is 1 too, but
  // a state differing in one attribute must not be scored from that row by all three
  pil::AssociationTable T(4, 5, 2);
  T.set_raw(G("grasp"), A("object"), H("free"), A("close"), 1, 1);
  const pil::State other{G("pointing"), A("open"), H("occupied")};
  const auto q = pil::anticipate(T, other);
  // no single attribute of `other` matches the row: every set is uniform
  for (double x : q) EXPECT_DOUBLE_EQ(x, 0.2);
}

}  // namespace
