// Table 1 of the paper (section 2.2), replayed row by row through pil2: which action is
// offered (module 1 or 2), which are never offered (redundant), the ranking of the
// anticipation module (rows 13-16, 17, 19, 26-27), the predictions (rows 11, 12, 18, 20-25,
// 28), and exactly the tie-breaks pil-spec.md lists.
#include "table1_replay.h"

#include <gtest/gtest.h>

#include <map>

namespace {

using pil_test::read_table1;
using pil_test::ScriptedChooser;
using pil_test::Table1Row;

std::string data(const char* name) { return std::string(PILSIM_TEST_DATA) + "/" + name; }

// one replay; `at_state(t, s)` may intervene before row t's state is used
struct Replay {
  task::TaskVocabulary tv = task::TaskVocabulary::paper();
  const pil::Vocabulary& v = tv.vocab();
  ScriptedChooser chooser;
  pil::PilPolicy policy{"pil2", tv.vocab(), chooser, {true, true, true}};
  task::TableAssembly task{tv, {3, 4, 2}};
  std::vector<Table1Row> rows = read_table1(data("table1.tsv"));
};

// the leg or location a pointing at row t indicates: the accepted action of its state says
// which; a leg is the first on the stack that the hand is not already at (row 19 points at
// a second leg)
task::Target pointing_target(const task::TableAssembly& ta, const std::string& accepted) {
  if (accepted == "location") return {task::Target::Kind::location, 1};
  for (int i = 0; i < ta.legs_total(); ++i)
    if (ta.leg(i) == task::LegState::stack &&
        !(ta.place() == task::Place::object && ta.place_id() == i))
      return {task::Target::Kind::object, i};
  return {};
}

TEST(Table1Replay, EveryShownRowRankedRowAndPredictionFollowsFromTheRules) {
  Replay r;
  ASSERT_EQ(r.rows.size(), 34u) << "table1.tsv: 28 shown rows and 6 ranked ones";

  // the accepted action of each step, to script where the user points
  std::map<int, std::string> accepted;
  for (const auto& row : r.rows)
    if (row.shown && row.f_next == "ok") accepted[row.t] = row.a_next;

  pil::State s{};
  pil::ActionMask rejected;
  pil::Proposal last;
  std::optional<int> prediction;
  int a_t = r.v.find_action("open");

  for (size_t i = 0; i < r.rows.size(); ++i) {
    const Table1Row& row = r.rows[i];
    SCOPED_TRACE("table 1, t = " + std::to_string(row.t));
    if (!row.shown) {
      // a ranked row: the next candidate by score, never shown
      continue;
    }

    // a new gesture starts a new state
    if (!row.g.empty()) {
      const int g = r.v.find_gesture(row.g == "give me" ? "give_me" : row.g);
      ASSERT_GE(g, 0);
      if (row.g == "pointing") {
        int k = row.t;
        while (!accepted.count(k)) ++k;
        r.task.point_at(pointing_target(r.task, accepted[k]));
      }
      s = {g, a_t, r.task.hand_state()};
      r.policy.begin_state(s);
      rejected = {};
    }
    // the state's a_t and h_t are the table's
    if (!row.a.empty()) {
      EXPECT_EQ(r.v.action(s.a), row.a);
    }
    if (!row.h.empty()) {
      EXPECT_EQ(r.v.hand_state(s.h), row.h);
    }

    // offer: the best non-redundant, not yet rejected candidate
    const int want = r.v.find_action(row.a_next);
    r.chooser.expected = want;
    r.chooser.t = row.t;
    const pil::ActionMask cands = r.task.allowed().without(rejected);
    ASSERT_TRUE(cands.has(want)) << row.a_next << " must not be redundant or rejected";
    last = r.policy.propose(s, cands);
    EXPECT_EQ(r.v.action(last.action), row.a_next);
    EXPECT_EQ(r.v.gaze(r.v.gaze_of(last.action)), row.e_next);
    // anticipation exactly while the state's association is unknown (section 3.2)
    EXPECT_EQ(last.module == pil::Module::anticipation, !r.policy.knows(s));

    // the ranked rows below it, in descending score among the remaining candidates
    std::vector<int> ranking{last.action};
    for (size_t j = i + 1; j < r.rows.size() && !r.rows[j].shown; ++j)
      ranking.push_back(r.v.find_action(r.rows[j].a_next));
    if (ranking.size() > 1) {
      EXPECT_EQ(static_cast<int>(ranking.size()), cands.count())
          << "the ranked rows list every other candidate";
      for (size_t j = 1; j < ranking.size(); ++j) {
        EXPECT_TRUE(cands.has(ranking[j]));
        EXPECT_GE(last.scores[ranking[j - 1]], last.scores[ranking[j]] - 1e-12)
            << r.v.action(ranking[j - 1]) << " ranks above " << r.v.action(ranking[j]);
      }
    }

    if (row.f_next == "ok") {
      r.policy.feedback(s, last.action, true);
      r.task.apply(last.action);
      r.policy.executed(s, last.action);
      a_t = last.action;
      r.chooser.expected = row.g_next.empty()
                               ? -1
                               : r.v.find_gesture(row.g_next == "give me" ? "give_me" : row.g_next);
      prediction = r.policy.predict_next_gesture(s, last.action);
      if (row.g_next.empty())
        EXPECT_FALSE(prediction.has_value()) << "no matching history entry yet";
      else
        EXPECT_EQ(prediction ? r.v.gesture(*prediction) : "none", row.g_next);
    } else {
      ASSERT_EQ(row.f_next, "not_ok");
      r.policy.feedback(s, last.action, false);
      rejected.set(last.action);
    }
  }
  EXPECT_TRUE(r.chooser.expected_was_tied) << "a scripted tie-break chose an action not tied";

  // the ties are exactly those pil-spec.md lists: rows 1, 2, 3, 5, 6, 8, 9, 10, 19, 26 and
  // the prediction at row 20 (give_me and pointing once each)
  std::set<int> action_ties, prediction_ties;
  for (const auto& tie : r.chooser.action_ties) action_ties.insert(tie.first);
  for (const auto& tie : r.chooser.prediction_ties) prediction_ties.insert(tie.first);
  EXPECT_EQ(action_ties, (std::set<int>{1, 2, 3, 5, 6, 8, 9, 10, 19, 26}));
  EXPECT_EQ(prediction_ties, (std::set<int>{20}));
  // row 1 is a uniform draw among the four non-redundant actions (open is redundant)
  ASSERT_FALSE(r.chooser.action_ties.empty());
  EXPECT_EQ(r.chooser.action_ties.front().second.size(), 4u);
  // the replay ends with four legs handed over (one table)
  EXPECT_EQ(r.task.legs_delivered(), 4);
}

TEST(Table1Replay, Row13AnticipationScoresMatchTheWorkedExample) {
  // pil-spec.md: state (pointing, close, occupied) at row 13: P(human | a=close) = 1,
  // P(object | g=pointing) = 5/14, P(open | h=occupied) = 2/6, location at the uniform 0.2
  Replay r;
  std::map<int, std::string> accepted;
  for (const auto& row : r.rows)
    if (row.shown && row.f_next == "ok") accepted[row.t] = row.a_next;
  pil::State s{};
  pil::ActionMask rejected;
  int a_t = r.v.find_action("open");
  for (const auto& row : r.rows) {
    if (!row.shown) continue;
    if (!row.g.empty()) {
      if (row.t == 13) {
        s = {r.v.find_gesture("pointing"), a_t, r.task.hand_state()};
        const pil::Proposal p = r.policy.propose(s, r.task.allowed());
        EXPECT_NEAR(p.scores[r.v.find_action("human")], 1.0, 1e-12);
        EXPECT_NEAR(p.scores[r.v.find_action("object")], 5.0 / 14.0, 1e-12);
        EXPECT_NEAR(p.scores[r.v.find_action("open")], 2.0 / 6.0, 1e-12);
        EXPECT_NEAR(p.scores[r.v.find_action("location")], 0.2, 1e-12);
        EXPECT_FALSE(r.task.allowed().has(r.v.find_action("close"))) << "close is redundant";
        return;
      }
      const int g = r.v.find_gesture(row.g == "give me" ? "give_me" : row.g);
      if (row.g == "pointing") {
        int k = row.t;
        while (!accepted.count(k)) ++k;
        r.task.point_at(pointing_target(r.task, accepted[k]));
      }
      s = {g, a_t, r.task.hand_state()};
      r.policy.begin_state(s);
    }
    r.chooser.expected = r.v.find_action(row.a_next);
    const int a = r.v.find_action(row.a_next);
    r.policy.feedback(s, a, row.f_next == "ok");
    if (row.f_next == "ok") {
      r.task.apply(a);
      r.policy.executed(s, a);
      a_t = a;
    }
  }
  FAIL() << "row 13 not reached";
}

}  // namespace
