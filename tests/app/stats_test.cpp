// Sweep statistics and figures (issue 19, item 5): Student's t, paired differences on the
// shared seeds, summary.json's new fields, comparison.md, learning.png and figure4_bars.png.
#include "app/stats.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "app/charts.h"
#include "app/sweep.h"

namespace {

TEST(Stats, TQuantile) {
  EXPECT_NEAR(app::t_quantile_975(19), 2.093, 5e-4);
  EXPECT_NEAR(app::t_quantile_975(1), 12.706, 5e-4);
  EXPECT_NEAR(app::t_quantile_975(4), 2.776, 5e-4);
  // past the table: the expansion, against published values
  EXPECT_NEAR(app::t_quantile_975(31), 2.039513, 1e-5);
  EXPECT_NEAR(app::t_quantile_975(40), 2.021075, 1e-5);
  EXPECT_NEAR(app::t_quantile_975(120), 1.979930, 1e-5);
  EXPECT_GT(app::t_quantile_975(30), app::t_quantile_975(31));
  EXPECT_THROW(app::t_quantile_975(0), std::invalid_argument);
}

TEST(Stats, PairedDifferenceWithItselfIsZero) {
  const std::vector<double> x{3, 9, 4, 12, 7, 7};
  const auto p = app::paired_diff(x, x);
  EXPECT_EQ(p.n, 6);
  EXPECT_TRUE(p.has_ci);
  EXPECT_EQ(p.mean, 0.0);
  EXPECT_EQ(p.sd, 0.0);
  EXPECT_EQ(p.lo, 0.0);
  EXPECT_EQ(p.hi, 0.0);
}

TEST(Stats, HandComputedConfidenceIntervals) {
  // d = 1..20: mean 10.5, sd sqrt(35), half width t_{0.975,19} sqrt(35) / sqrt(20)
  std::vector<double> x, zero(20, 0.0);
  for (int i = 1; i <= 20; ++i) x.push_back(i);
  const auto p = app::paired_diff(x, zero);
  EXPECT_NEAR(p.mean, 10.5, 1e-12);
  EXPECT_NEAR(p.sd, 5.916079783, 1e-9);
  EXPECT_NEAR(p.lo, 7.731189433, 1e-6);
  EXPECT_NEAR(p.hi, 13.268810567, 1e-6);
  // five pairs, d = 1, 0, 2, 3, 3: mean 1.8, sd 1.30384, t_{0.975,4} = 2.776445
  const auto q = app::paired_diff({3, 5, 4, 6, 8}, {2, 5, 2, 3, 5});
  EXPECT_NEAR(q.mean, 1.8, 1e-12);
  EXPECT_NEAR(q.lo, 0.181068215, 1e-6);
  EXPECT_NEAR(q.hi, 3.418931785, 1e-6);
  // one pair: no interval
  const auto one = app::paired_diff({4}, {1});
  EXPECT_FALSE(one.has_ci);
  EXPECT_EQ(one.mean, 3.0);
  EXPECT_THROW(app::paired_diff({1, 2}, {1}), std::invalid_argument);
}

TEST(Stats, ReferenceIsReactiveIfPresent) {
  EXPECT_EQ(app::reference_method({"pil2", "reactive", "pil1"}), "reactive");
  EXPECT_EQ(app::reference_method({"pil2", "pil1"}), "pil2");
}

app::SweepResult sweep(std::vector<std::string> methods, std::vector<double> rates, int jobs) {
  app::SweepOptions o;
  o.methods = std::move(methods);
  o.rates = std::move(rates);
  o.reps = 6;
  o.jobs = jobs;
  o.seed = 5;
  return app::run_sweep(app::parse_scenario(nlohmann::json::object(), "default.json"), o);
}

TEST(Stats, SweepComparisonsOnTheSharedSeeds) {
  const auto r = sweep({"pil2", "reactive", "pil1"}, {0.7, 1.0}, 2);
  const auto c = app::compare(r);
  ASSERT_EQ(c.size(), r.summary.size());
  for (size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(c[i].vs, "reactive");
    EXPECT_EQ(c[i].gestures.n, 6);
    EXPECT_EQ(c[i].method, r.summary[i].method);
    // the mean of the paired differences is the difference of the means
    double ref_g = 0.0;
    for (const auto& row : r.summary)
      if (row.method == "reactive" && row.detection_rate == c[i].detection_rate)
        ref_g = row.gestures_mean;
    EXPECT_NEAR(c[i].gestures.mean, r.summary[i].gestures_mean - ref_g, 1e-9);
    if (c[i].method == "reactive") {
      EXPECT_EQ(c[i].gestures.mean, 0.0);
      EXPECT_EQ(c[i].gestures.lo, c[i].gestures.hi);
      EXPECT_EQ(c[i].actions.lo, 0.0);
      EXPECT_EQ(c[i].actions.hi, 0.0);
    } else {
      // the proactive methods need fewer gestures than reactive on the same seeds
      EXPECT_LT(c[i].gestures.mean, 0.0) << c[i].method << " " << c[i].detection_rate;
      EXPECT_LE(c[i].gestures.lo, c[i].gestures.mean);
      EXPECT_GE(c[i].gestures.hi, c[i].gestures.mean);
    }
  }
  // summary.json keeps its fields and gains the comparison
  const nlohmann::json before = app::summary_json(r);
  nlohmann::json after = before;
  app::add_comparisons(after, c);
  ASSERT_EQ(after.size(), before.size());
  for (size_t i = 0; i < after.size(); ++i) {
    for (const auto& [k, v] : before[i].items()) EXPECT_EQ(after[i][k], v) << k;
    EXPECT_EQ(after[i]["vs"], "reactive");
    ASSERT_TRUE(after[i]["gestures_diff_ci95"].is_array());
    EXPECT_EQ(after[i]["gestures_diff_ci95"].size(), 2u);
    EXPECT_TRUE(after[i].contains("actions_diff_mean"));
    EXPECT_TRUE(after[i]["actions_diff_ci95"].is_array());
    EXPECT_TRUE(after[i].contains("ie_s_mean") && after[i].contains("nt_s_mean") &&
                after[i].contains("rad_mean"));
  }
  const std::string md = app::comparison_md(r, c);
  EXPECT_NE(md.find("## d = 0.70"), std::string::npos);
  EXPECT_NE(md.find("## d = 1.00"), std::string::npos);
  EXPECT_NE(md.find("| reactive | 6 |"), std::string::npos);
  // one table per rate: a heading each, and a line per method under it
  size_t headings = 0;
  for (size_t at = md.find("\n## d = "); at != std::string::npos; at = md.find("\n## d = ", at + 1))
    ++headings;
  EXPECT_EQ(headings, 2u);
  const size_t second = md.find("## d = 1.00");
  EXPECT_NE(md.find("| pil1 | 6 |", second), std::string::npos);
  EXPECT_NE(md.find("| pil2 | 6 |", second), std::string::npos);
  // the same with one job
  const auto r1 = sweep({"pil2", "reactive", "pil1"}, {0.7, 1.0}, 1);
  EXPECT_EQ(app::comparison_md(r1, app::compare(r1)), md);
}

TEST(Stats, FiguresAreWritten) {
  const auto dir = std::filesystem::temp_directory_path() / "pilsim_stats_test";
  std::filesystem::create_directories(dir);
  const auto r = sweep({"reactive", "pil2", "irl2@0.3"}, {0.8}, 2);
  const std::string bars = (dir / "figure4_bars.png").string();
  const std::string curve = (dir / "learning.png").string();
  std::filesystem::remove(bars);
  std::filesystem::remove(curve);
  ASSERT_TRUE(app::write_figure4_bars(bars, r.summary));
  ASSERT_TRUE(app::write_learning_png(curve, app::mean_curves(r)));
  for (const auto& f : {bars, curve}) {
    ASSERT_GT(std::filesystem::file_size(f), 1000u) << f;
    const cv::Mat img = cv::imread(f);
    ASSERT_FALSE(img.empty()) << f;
    EXPECT_GT(img.cols, 700);
    EXPECT_GT(img.rows, 500);
    // something was drawn in a method's colour (the first palette entry, bgr 180 119 31)
    int coloured = 0;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x)
        coloured += img.at<cv::Vec3b>(y, x) == cv::Vec3b(180, 119, 31);
    EXPECT_GT(coloured, 50) << f;
  }
  EXPECT_FALSE(app::write_figure4_bars(bars, {}));
  EXPECT_FALSE(app::write_learning_png(curve, {}));
}

}  // namespace
