// The sweep of section 4.1: independent of the number of jobs; the paper's findings.
#include "app/sweep.h"

#include <gtest/gtest.h>

#include "app/episode_files.h"
#include "app/stats.h"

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

namespace {

// a noise-scale grid's results as run_sweep leaves them, with made-up counters (the camera
// itself is tested end to end by cli.sweep_shards_merge)
app::SweepResult noise_grid_result() {
  app::SweepGrid g;
  g.methods = {"reactive", "pil2"};
  g.rates = {app::kMeasured};
  g.noise_scales = {1.0, 3.0};
  g.reps = 2;
  app::SweepResult r;
  r.episodes = g.cells();
  for (auto& e : r.episodes) {
    // the camera reads every gesture at scale 1 and one of two at scale 3
    e.counters.instruction_gestures = e.noise_scale < 2 ? 10 : 20;
    e.counters.detected_correctly = 10;
    e.completed = true;
  }
  r.summary = app::summarize(r.episodes, g.methods, g.rates, g.reps, g.noise_scales);
  return r;
}

}  // namespace

TEST(SweepNoiseScales, TheCameraGridsConditionsAreItsNoiseScales) {
  // issue 17: with the camera the detection rate is measured, so the grid varies the noise
  app::SweepGrid g;
  g.methods = {"pil2"};
  g.rates = {app::kMeasured};
  g.noise_scales = {0.5, 3.0};
  g.reps = 2;
  const auto cells = g.cells();
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[2].noise_scale, 3.0);
  EXPECT_EQ(cells[2].rep, 0);
  EXPECT_EQ(cells[0].seed, cells[2].seed);  // the same users in every condition
  EXPECT_EQ(app::episode_file_name(cells[3]), "pil2_n3.000_r01.json");
  app::SweepEpisode rate_cell;
  rate_cell.method = "pil2";
  rate_cell.detection_rate = 0.6;
  EXPECT_EQ(app::episode_file_name(rate_cell), "pil2_d0.600_r00.json");
}

TEST(SweepNoiseScales, OutputsNameTheNoiseScaleAndTheMeasuredRate) {
  const app::SweepResult r = noise_grid_result();
  ASSERT_EQ(r.summary.size(), 4u);
  EXPECT_EQ(r.summary[1].noise_scale, 3.0);
  EXPECT_NEAR(r.summary[0].measured_mean, r.episodes[0].counters.detection_rate_measured(), 1e-12);
  EXPECT_GT(r.summary[0].measured_mean, r.summary[1].measured_mean);
  const std::string csv = app::results_csv(r);
  EXPECT_EQ(csv.substr(0, csv.find(',', 7)), "method,noise_scale");
  const auto j = app::summary_json(r);
  EXPECT_FALSE(j[0].contains("detection_rate"));
  EXPECT_EQ(j[1]["noise_scale"], 3.0);
  EXPECT_TRUE(j[1].contains("detection_rate_measured_mean"));
  // comparison.md: a table per noise scale, each paired on the same seeds
  const auto cmp = app::compare(r);
  const std::string md = app::comparison_md(r, cmp);
  EXPECT_NE(md.find("## noise scale 1.00"), std::string::npos) << md;
  EXPECT_NE(md.find("## noise scale 3.00"), std::string::npos) << md;
  EXPECT_EQ(md.find("d = -1"), std::string::npos) << md;
  EXPECT_EQ(cmp[3].gestures.n, 2);
  EXPECT_EQ(cmp[3].noise_scale, 3.0);
}
