// Module 1 (section 3.1, equations 2 to 4).
#include "pil/association_table.h"

#include <gtest/gtest.h>

#include <numeric>

#include "pil/rng.h"

namespace {

const pil::Vocabulary kV = pil::Vocabulary::paper();

int A(const char* name) { return kV.find_action(name); }

TEST(AssociationTable, ComplementFeedbackExampleOfSection31) {
  // t = 1 of table 1: s_1 = (pointing, open, free), a_2 = location, not ok: T(s_1, location)
  // stays, T(s_1, human), T(s_1, close), T(s_1, open) and T(s_1, object) gain one
  pil::AssociationTable T(kV.num_gestures(), kV.num_actions(), kV.num_hand_states());
  const pil::State s1{kV.find_gesture("pointing"), A("open"), kV.find_hand_state("free")};
  T.complement_feedback(s1, A("location"));
  EXPECT_EQ(T.count(s1, A("location")), 0);
  for (const char* a : {"human", "close", "open", "object"}) EXPECT_EQ(T.count(s1, A(a)), 1) << a;
  // P(a | s) (equation 2): a quarter each, location zero
  const auto p = T.probabilities(s1);
  EXPECT_DOUBLE_EQ(p[A("location")], 0.0);
  EXPECT_DOUBLE_EQ(p[A("object")], 0.25);
  // a complement update is not an ok: the association stays unknown
  EXPECT_FALSE(T.known(s1));
  EXPECT_EQ(T.ok_count(s1, A("object")), 0);
}

TEST(AssociationTable, OkFeedbackIncrementsOneCellAndMakesTheStateKnown) {
  pil::AssociationTable T(kV.num_gestures(), kV.num_actions(), kV.num_hand_states());
  const pil::State s{kV.find_gesture("grasp"), A("object"), kV.find_hand_state("free")};
  T.reinforce(s, A("close"));  // equation 3
  EXPECT_EQ(T.count(s, A("close")), 1);
  EXPECT_EQ(T.row_sum(s), 1);
  EXPECT_TRUE(T.known(s));
  EXPECT_DOUBLE_EQ(T.probabilities(s)[A("close")], 1.0);
}

TEST(AssociationTable, UnseenStateIsUniform) {
  pil::AssociationTable T(kV.num_gestures(), kV.num_actions(), kV.num_hand_states());
  for (double p : T.probabilities({0, 0, 0})) EXPECT_DOUBLE_EQ(p, 1.0 / kV.num_actions());
}

TEST(AssociationTable, ProbabilitiesStayNormalisedAndCountsNonNegativeAfterAnyUpdates) {
  // 200 random sequences of 300 random ok / not-ok updates each
  pil::Rng rng(42);
  for (int seq = 0; seq < 200; ++seq) {
    pil::AssociationTable T(kV.num_gestures(), kV.num_actions(), kV.num_hand_states());
    for (int k = 0; k < 300; ++k) {
      const pil::State s{static_cast<int>(rng.below(4)), static_cast<int>(rng.below(5)),
                         static_cast<int>(rng.below(2))};
      const int a = static_cast<int>(rng.below(5));
      if (rng.bernoulli(0.5))
        T.reinforce(s, a);
      else
        T.complement_feedback(s, a);
      const auto p = T.probabilities(s);
      const double sum = std::accumulate(p.begin(), p.end(), 0.0);
      ASSERT_NEAR(sum, 1.0, 1e-12);
      for (int x = 0; x < 5; ++x) {
        ASSERT_GE(T.count(s, x), 0);
        ASSERT_GE(p[x], 0.0);
        ASSERT_LE(T.ok_count(s, x), T.count(s, x));
      }
    }
  }
}

TEST(AssociationTable, SetRawRejectsInconsistentCounts) {
  pil::AssociationTable T(4, 5, 2);
  EXPECT_THROW(T.set_raw(0, 0, 0, 0, 1, 2), std::invalid_argument);
  EXPECT_THROW(T.set_raw(0, 0, 0, 0, -1, 0), std::invalid_argument);
}

}  // namespace
