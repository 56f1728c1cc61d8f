// The methods of section 4.1: names, the IRL baselines' Q-learning, the oracle's prior,
// and saving / loading what was learnt.
#include <gtest/gtest.h>

#include "pil/pil_policy.h"
#include "pil/policy.h"
#include "pil/q_learning_policy.h"

namespace {

const pil::Vocabulary kV = pil::Vocabulary::paper();
int A(const char* n) { return kV.find_action(n); }
int G(const char* n) { return kV.find_gesture(n); }

struct First final : pil::Chooser {
  int pick(const std::vector<int>& tied, pil::ChoiceKind) override { return tied.front(); }
};

TEST(Policies, NamesOfTheMethods) {
  for (const auto& m : pil::paper_methods()) EXPECT_TRUE(pil::is_known_method(m)) << m;
  EXPECT_TRUE(pil::is_known_method("irl2"));
  EXPECT_FALSE(pil::is_known_method("irl1@0"));
  EXPECT_FALSE(pil::is_known_method("irl1@x"));
  EXPECT_FALSE(pil::is_known_method("pil3"));
  First c;
  EXPECT_THROW(pil::make_policy("pil3", kV, c, {}), std::invalid_argument);
  EXPECT_TRUE(pil::make_policy("pil1", kV, c, {})->proactive());
  EXPECT_FALSE(pil::make_policy("reactive", kV, c, {})->proactive());
  EXPECT_FALSE(pil::make_policy("irl1", kV, c, {})->proactive());
}

TEST(Policies, Irl1QLearningUpdateWithDiscount) {
  First c;
  pil::QLearningPolicy q("irl1", kV, c, 0.3, 0.75);
  const pil::State s{G("pointing"), A("open"), 0};
  const pil::State s2{G("grasp"), A("object"), 0};
  q.begin_state(s);
  // not ok: Q(s, location) = 0 + 0.3 (-1 + 0.75 * 0 - 0) = -0.3
  q.feedback(s, A("location"), false);
  EXPECT_DOUBLE_EQ(q.q(s, A("location")), -0.3);
  // ok on object: waits for the successor; bootstraps from max Q(s2) = 0
  q.feedback(s, A("object"), true);
  q.executed(s, A("object"));
  EXPECT_DOUBLE_EQ(q.q(s, A("object")), 0.0);
  q.begin_state(s2);
  EXPECT_DOUBLE_EQ(q.q(s, A("object")), 0.3);
  // a second visit: 0.3 + 0.3 (1 + 0.75 * max Q(s2) - 0.3), with Q(s2, close) = 0.3 first
  q.feedback(s2, A("close"), true);
  q.begin_state(s);  // successor s: max Q(s) = 0.3
  EXPECT_DOUBLE_EQ(q.q(s2, A("close")), 0.3 * (1 + 0.75 * 0.3));
  EXPECT_TRUE(q.knows(s2));
  // the argmax prefers object in s now, and never a rejected action over an untried one
  const auto p = q.propose(s, pil::ActionMask::all(5));
  EXPECT_EQ(p.action, A("object"));
  EXPECT_EQ(p.module, pil::Module::q_learning);
}

TEST(Policies, Irl2HasNoDiscount) {
  First c;
  auto p = pil::make_policy("irl2@0.9", kV, c, {});
  auto* q = dynamic_cast<pil::QLearningPolicy*>(p.get());
  ASSERT_NE(q, nullptr);
  EXPECT_DOUBLE_EQ(q->alpha(), 0.9);
  EXPECT_DOUBLE_EQ(q->gamma(), 0.0);
  const pil::State s{0, 0, 0};
  q->feedback(s, 1, true);
  q->end_episode();  // terminal: no successor
  EXPECT_DOUBLE_EQ(q->q(s, 1), 0.9);
}

TEST(Policies, OracleKnowsTheUsersMeaningsFromTheStart) {
  First c;
  std::vector<std::vector<int>> meanings(4);
  meanings[G("grasp")] = {A("close")};
  meanings[G("pointing")] = {A("object"), A("location")};
  auto p = pil::make_policy("oracle", kV, c, meanings);
  const pil::State s{G("grasp"), A("object"), 0};
  EXPECT_TRUE(p->knows(s));
  EXPECT_EQ(p->propose(s, pil::ActionMask::all(5)).action, A("close"));
  // pointing: object or location, whichever is not redundant
  pil::ActionMask no_object = pil::ActionMask::all(5);
  no_object.clear(A("object"));
  EXPECT_EQ(p->propose({G("pointing"), A("close"), 1}, no_object).action, A("location"));
  // a gesture without a meaning is unknown
  EXPECT_FALSE(p->knows({G("release"), A("human"), 1}));
}

TEST(Policies, ReactiveNeverPredictsNorCorrects) {
  First c;
  auto p = pil::make_policy("reactive", kV, c, {});
  const pil::State s{G("pointing"), A("open"), 0};
  p->begin_state(s);
  p->feedback(s, A("object"), true);
  p->executed(s, A("object"));
  p->begin_state({G("grasp"), A("object"), 0});
  EXPECT_FALSE(p->predict_next_gesture(s, A("object")).has_value());
  const auto corr = p->correct_gesture(G("release"), s, A("object"), 0, pil::ActionMask(), true);
  EXPECT_FALSE(corr.corrected);
  EXPECT_FALSE(corr.invalid);
}

TEST(Policies, KnowledgeRoundTripCarriesTableAndHistory) {
  First c;
  pil::PilPolicy a("pil2", kV, c, {true, true, true});
  const pil::State s{G("pointing"), A("open"), 0};
  a.begin_state(s);
  a.feedback(s, A("location"), false);
  a.feedback(s, A("object"), true);
  a.executed(s, A("object"));
  a.begin_state({G("grasp"), A("object"), 0});
  const pil::Knowledge k = a.knowledge();

  pil::PilPolicy b("pil2", kV, c, {true, true, true});
  b.load(k);
  for (int x = 0; x < 5; ++x) {
    EXPECT_EQ(b.table().count(s, x), a.table().count(s, x));
    EXPECT_EQ(b.table().ok_count(s, x), a.table().ok_count(s, x));
  }
  EXPECT_EQ(b.predict_next_gesture(s, A("object")), G("grasp"));
  EXPECT_TRUE(b.knows(s));

  // Q values do not start a PIL method
  pil::Knowledge q_only = k;
  q_only.table.clear();
  q_only.q.push_back({0, 0, 0, 1, 0.5});
  EXPECT_THROW(b.load(q_only), std::invalid_argument);

  // another vocabulary does not fit
  pil::Knowledge bad = k;
  bad.actions.pop_back();
  EXPECT_THROW(b.load(bad), std::invalid_argument);
}

}  // namespace
