// The sweep of section 4.1: independent of the number of jobs; the paper's findings.
#include "app/sweep.h"

#include <gtest/gtest.h>

#include <map>

namespace {

app::SweepResult sweep(int jobs, int reps) {
  const app::Scenario sc = app::parse_scenario(nlohmann::json::object(), "default.json");
  app::SweepOptions o;
  o.methods = pil::paper_methods();
  o.rates = {0.6, 0.8, 1.0};
  o.reps = reps;
  o.jobs = jobs;
  o.seed = 1;
  return app::run_sweep(sc, o);
}

TEST(Sweep, SameResultsWithOneAndTwoJobs) {
  EXPECT_EQ(app::results_csv(sweep(1, 4)), app::results_csv(sweep(2, 4)));
}

TEST(Sweep, SummaryHasARowPerMethodAndRate) {
  const auto r = sweep(2, 3);
  EXPECT_EQ(r.summary.size(), 8u * 3u);
  EXPECT_EQ(r.episodes.size(), 8u * 3u * 3u);
  for (const auto& row : r.summary) {
    EXPECT_EQ(row.episodes, 3);
    EXPECT_EQ(row.completed, 3) << row.method << " " << row.detection_rate;
    EXPECT_GT(row.gestures_mean, 0.0);
  }
}

TEST(Sweep, PapersFindingsThatThisImplementationShows) {
  // section 4.1 / figure 4, on the default experiment (3 tables, 20 repetitions): counts
  // fall as d rises; the proactive methods need fewer gestures and fewer robot actions than
  // reactive and the IRL methods at every d; the oracle is at or below pil2. (docs/protocol.md discusses the
  // findings that a faithful implementation does not show.)
  const auto r = sweep(2, 20);
  std::map<std::pair<std::string, double>, app::SummaryRow> cells;
  for (const auto& row : r.summary) cells[{row.method, row.detection_rate}] = row;
  auto cell = [&](const std::string& m, double d) { return cells.at({m, d}); };
  for (const auto& m : pil::paper_methods()) {
    EXPECT_GT(cell(m, 0.6).gestures_mean, cell(m, 1.0).gestures_mean) << m;
    EXPECT_GT(cell(m, 0.6).actions_mean, cell(m, 1.0).actions_mean) << m;
  }
  for (double d : {0.6, 0.8, 1.0}) {
    for (const char* slow : {"reactive", "irl1@0.3", "irl1@0.9", "irl2@0.3", "irl2@0.9"}) {
      EXPECT_LT(cell("pil1", d).gestures_mean, cell(slow, d).gestures_mean) << slow << d;
      EXPECT_LT(cell("pil2", d).gestures_mean, cell(slow, d).gestures_mean) << slow << d;
      // robot actions count face gazes (section 4.1, E includes face): a proactive robot
      // that goes on from its prediction saves them
      EXPECT_LT(cell("pil1", d).actions_mean, cell(slow, d).actions_mean) << slow << d;
      EXPECT_LT(cell("pil2", d).actions_mean, cell(slow, d).actions_mean) << slow << d;
    }
    EXPECT_LE(cell("oracle", d).gestures_mean, cell("pil2", d).gestures_mean) << d;
    EXPECT_LE(cell("oracle", d).actions_mean, cell("pil2", d).actions_mean) << d;
  }
}

}  // namespace
