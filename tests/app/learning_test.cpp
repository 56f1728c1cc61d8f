// Learning curves (issue 19, item 4): run's per-leg counts sum back to the episode's
// counters; a sweep's mean curve is the mean over its episodes, whatever the jobs.
#include "app/learning.h"

#include <gtest/gtest.h>

#include "app/factory.h"
#include "app/sweep.h"

namespace {

app::Scenario default_scenario() {
  return app::parse_scenario(nlohmann::json::object(), "default.json");
}

loop::EpisodeResult episode(const std::string& method, double rate, std::uint64_t seed) {
  const app::Scenario sc = default_scenario();
  app::EpisodeSpec spec = app::default_spec(sc);
  spec.world = "symbolic";
  spec.perception = "oracle";
  spec.method = method;
  spec.detection_rate = rate;
  spec.seed = seed;
  return app::run_episode(sc, spec).result;
}

TEST(Learning, DefaultEpisodeHasTwelveDeliveredLegs) {
  const auto r = episode(app::default_spec(default_scenario()).method, 1.0, 1);
  ASSERT_TRUE(r.completed);
  const auto legs = app::learning_curve(r.trace);
  ASSERT_EQ(legs.size(), 12u);
  std::vector<int> seen;
  for (size_t i = 0; i < legs.size(); ++i) {
    EXPECT_EQ(legs[i].leg, static_cast<int>(i) + 1);
    EXPECT_TRUE(legs[i].delivered);
    EXPECT_GE(legs[i].leg_id, 0);
    EXPECT_GE(legs[i].instruction_gestures, 0);
    seen.push_back(legs[i].leg_id);
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(std::unique(seen.begin(), seen.end()), seen.end()) << "a leg delivered twice";
  // the csv: a header and a line per leg
  const std::string csv = app::learning_csv(legs);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
  EXPECT_EQ(csv.rfind("leg,leg_id,delivered,rows,gestures,instruction_gestures,", 0), 0u);
}

TEST(Learning, LegsSumBackToTheCounters) {
  int checked = 0, with_predictions = 0, with_rejections = 0;
  for (const std::string m : {"reactive", "pil1", "pil2", "irl2@0.3", "oracle"})
    for (double d : {0.6, 0.8, 1.0})
      for (std::uint64_t seed : {1u, 7u}) {
        const auto r = episode(m, d, seed);
        const auto legs = app::learning_curve(r.trace);
        app::LegCounts sum;
        for (const auto& l : legs) sum += l;
        const loop::Counters& c = r.counters;
        const std::string at = m + " d=" + std::to_string(d) + " seed=" + std::to_string(seed);
        EXPECT_EQ(sum.rows, static_cast<int>(r.trace.size())) << at;
        EXPECT_EQ(sum.rows, c.action_gazes) << at;
        EXPECT_EQ(sum.instruction_gestures, c.instruction_gestures) << at;
        EXPECT_EQ(sum.feedback_gestures, c.feedback_gestures) << at;
        EXPECT_EQ(sum.gestures(), c.gestures()) << at;
        EXPECT_EQ(sum.manipulations, c.manipulations) << at;
        EXPECT_EQ(sum.predictions_used, c.predictions_used) << at;
        EXPECT_EQ(sum.predictions_rejected, c.predictions_rejected) << at;
        int delivered = 0;
        for (const auto& l : legs) delivered += l.delivered ? 1 : 0;
        EXPECT_EQ(delivered, c.legs_delivered) << at;
        with_predictions += c.predictions_used > 0;
        with_rejections += sum.rejections > 0;
        ++checked;
      }
  EXPECT_EQ(checked, 30);
  EXPECT_GT(with_predictions, 0) << "no episode used a prediction: the check proves little";
  EXPECT_GT(with_rejections, 0);
}

TEST(Learning, RemainderAndPredictionsFromAHandMadeTrace) {
  using loop::Source;
  auto row = [](bool ok, Source src, const std::string& note, std::vector<task::Sign::Kind> kinds) {
    loop::TraceRow r;
    r.ok = ok;
    r.source = src;
    r.went_on = src == Source::predicted;
    r.note = note;
    for (auto k : kinds) {
      loop::DetectedSign d;
      d.kind = k;
      r.detected.push_back(d);
    }
    return r;
  };
  const auto I = task::Sign::Kind::instruction, F = task::Sign::Kind::feedback;
  std::vector<loop::TraceRow> trace{
      row(false, Source::shown, "", {I, I, F}),
      row(true, Source::shown, "grasped leg 2", {}),
      row(true, Source::shown, "delivered leg 2 into the palm", {F}),
      row(false, Source::predicted, "", {F}),             // a prediction rejected
      row(true, Source::predicted, "grasped leg 0", {}),  // a prediction used
      row(true, Source::shown, "failed: out of reach", {I})};
  trace[5].went_on = true;  // went on from a prediction the user confirmed by showing it
  const auto legs = app::learning_curve(trace);
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_TRUE(legs[0].delivered);
  EXPECT_EQ(legs[0].leg_id, 2);
  EXPECT_EQ(legs[0].rows, 3);
  EXPECT_EQ(legs[0].instruction_gestures, 2);
  EXPECT_EQ(legs[0].feedback_gestures, 2);
  EXPECT_EQ(legs[0].rejections, 1);
  EXPECT_EQ(legs[0].manipulations, 2);
  EXPECT_EQ(legs[0].predictions_used, 0);
  EXPECT_FALSE(legs[1].delivered);
  EXPECT_EQ(legs[1].leg, 2);
  EXPECT_EQ(legs[1].leg_id, -1);
  EXPECT_EQ(legs[1].rows, 3);
  EXPECT_EQ(legs[1].predictions_used, 3);
  EXPECT_EQ(legs[1].predictions_rejected, 1);
  EXPECT_EQ(legs[1].manipulations, 1);  // the failed action is not one
  EXPECT_EQ(legs[1].instruction_gestures, 1);
}

app::SweepResult small_sweep(int jobs) {
  app::SweepOptions o;
  o.methods = {"reactive", "pil2", "irl1@0.3"};
  o.rates = {0.6, 1.0};
  o.reps = 5;
  o.jobs = jobs;
  o.seed = 3;
  return app::run_sweep(default_scenario(), o);
}

TEST(Learning, SweepCurveIsTheMeanOverItsEpisodes) {
  const auto r = small_sweep(2);
  const auto curves = app::mean_curves(r);
  ASSERT_EQ(curves.size(), 3u * 2u * 12u);  // every episode delivers its 12 legs
  int checked = 0;
  for (const auto& m : curves) {
    double g = 0.0, fb = 0.0, pu = 0.0;
    int n = 0;
    for (const auto& e : r.episodes) {
      if (e.method != m.method || e.detection_rate != m.detection_rate) continue;
      ASSERT_GE(e.legs.size(), static_cast<size_t>(m.leg));
      const auto& l = e.legs[m.leg - 1];
      g += l.gestures();
      fb += l.feedback_gestures;
      pu += l.predictions_used;
      ++n;
    }
    ASSERT_EQ(n, 5);
    EXPECT_EQ(m.episodes, 5);
    EXPECT_NEAR(m.gestures, g / n, 1e-12) << m.method << " leg " << m.leg;
    EXPECT_NEAR(m.feedback_gestures, fb / n, 1e-12);
    EXPECT_NEAR(m.predictions_used, pu / n, 1e-12);
    ++checked;
  }
  EXPECT_EQ(checked, 72);
  // learning: pil2 spends fewer gestures on its last leg than on its first
  double first = 0.0, last = 0.0;
  for (const auto& m : curves)
    if (m.method == "pil2" && m.detection_rate == 1.0) {
      if (m.leg == 1) first = m.gestures;
      if (m.leg == 12) last = m.gestures;
    }
  EXPECT_LT(last, first);
}

TEST(Learning, SameCurvesWithOneAndTwoJobs) {
  const auto one = small_sweep(1), two = small_sweep(2);
  const std::string csv = app::mean_curves_csv(app::mean_curves(one));
  EXPECT_EQ(csv, app::mean_curves_csv(app::mean_curves(two)));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 72);
  for (size_t i = 0; i < one.episodes.size(); ++i)
    EXPECT_EQ(app::learning_csv(one.episodes[i].legs), app::learning_csv(two.episodes[i].legs));
}

}  // namespace
