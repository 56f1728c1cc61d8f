// The user study of section 4.3 as it was run (assets/scenes/user_study.json): 22
// participants in two groups by which behaviour they meet first, two assemblies each from an
// empty T, and table 2 from them.
#include "app/study.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace {

app::Scenario study_scenario() {
  return app::load_scenario(std::string(PILSIM_SOURCE_DIR) + "/assets/scenes/user_study.json");
}

app::StudyResult study(int jobs) {
  app::StudyOptions o;
  o.jobs = jobs;
  o.seed = 7;
  return app::run_study(study_scenario(), o);
}

TEST(Study, TwoGroupsOfElevenEachMeetBothBehavioursInTheirOrder) {
  const auto r = study(2);
  ASSERT_EQ(r.assemblies.size(), 44u);
  std::map<int, std::set<std::string>> met;
  for (const auto& a : r.assemblies) {
    // group 1 first interacted with the reactive robot, group 2 with the proactive one
    const bool reactive_first = a.group == 1;
    EXPECT_EQ(a.behaviour, (a.order == 1) == reactive_first ? "reactive" : "proactive");
    EXPECT_EQ(a.group, a.participant <= 11 ? 1 : 2);
    EXPECT_EQ(a.method, a.behaviour == "reactive" ? "reactive" : "pil2");
    EXPECT_TRUE(a.completed) << "participant " << a.participant << " order " << a.order;
    EXPECT_EQ(a.counters.legs_delivered, 4);
    met[a.participant].insert(a.behaviour);
  }
  EXPECT_EQ(met.size(), 22u);
  for (const auto& [p, b] : met) EXPECT_EQ(b.size(), 2u) << p;
}

TEST(Study, AParticipantKeepsItsHabitsAcrossItsTwoAssembliesAndParticipantsDiffer) {
  const auto r = study(1);
  std::set<double> palm, early;
  for (size_t i = 0; i + 1 < r.assemblies.size(); i += 2) {
    const auto& a = r.assemblies[i];
    const auto& b = r.assemblies[i + 1];
    ASSERT_EQ(a.participant, b.participant);
    EXPECT_EQ(a.habits.palm_prob, b.habits.palm_prob);
    EXPECT_EQ(a.habits.early_gesture_prob, b.habits.early_gesture_prob);
    EXPECT_EQ(a.habits.unseen_prob, b.habits.unseen_prob);
    EXPECT_NE(a.seed, b.seed);  // a new assembly, a new episode
    palm.insert(a.habits.palm_prob);
    early.insert(a.habits.early_gesture_prob);
    for (double p : {a.habits.early_gesture_prob, a.habits.unseen_prob})
      EXPECT_TRUE(p >= 0.0 && p <= 0.2) << p;
  }
  EXPECT_EQ(palm, (std::set<double>{0.0, 0.5, 1.0}));  // every habit occurs among 22
  EXPECT_EQ(early.size(), 22u);
}

TEST(Study, Table2HasARowPerGroupAndBehaviourFromTheAssemblies) {
  const auto r = study(2);
  ASSERT_EQ(r.table2.size(), 4u);
  const char* order[] = {"reactive", "proactive", "reactive", "proactive"};
  for (size_t i = 0; i < 4; ++i) {
    const auto& row = r.table2[i];
    EXPECT_EQ(row.group, i < 2 ? 1 : 2);
    EXPECT_EQ(row.behaviour, order[i]);
    EXPECT_EQ(row.participants, 11);
    // the mean is the assemblies' own
    double g = 0.0, a = 0.0;
    for (const auto& e : r.assemblies)
      if (e.group == row.group && e.behaviour == row.behaviour)
        g += e.counters.gestures(), a += e.counters.robot_actions();
    EXPECT_NEAR(row.gestures_mean, g / 11.0, 1e-9);
    EXPECT_NEAR(row.actions_mean, a / 11.0, 1e-9);
  }
  const auto j = app::table2_json(r);
  ASSERT_EQ(j.size(), 4u);
  for (const char* k : {"group", "behaviour", "participants", "gestures_mean", "gestures_sd",
                        "actions_mean", "actions_sd"})
    EXPECT_TRUE(j[0].contains(k)) << k;
  EXPECT_NE(app::table2_md(r).find("| 2 | Proactive | 11 |"), std::string::npos);
}

TEST(Study, TheProactiveRobotNeedsFewerGesturesAndActionsAsInTheStudy) {
  // section 4.3: "the proactive robot requires fewer gestures and actions to finish the task"
  const auto r = study(2);
  ASSERT_EQ(r.summary.size(), 2u);
  EXPECT_LT(r.summary[1].gestures_mean, r.summary[0].gestures_mean);
  EXPECT_LT(r.summary[1].actions_mean, r.summary[0].actions_mean);
}

TEST(Study, SameTableWithOneAndTwoJobs) {
  EXPECT_EQ(app::study_csv(study(1)), app::study_csv(study(2)));
  EXPECT_EQ(app::table2_md(study(1)), app::table2_md(study(2)));
}

}  // namespace
