// eval-detector's tally (src/app/eval_tally.h): the views read as shown by the share of the hand
// seen (docs/vision.md, "Where the misses are"): a view counts in the band its share falls in,
// from each band's start up to the next's, the last to 1.
#include "app/eval_tally.h"

#include <gtest/gtest.h>

namespace {

vision::HandDetection reading(int gesture) {
  vision::HandDetection d;
  d.gesture = gesture;
  d.hand_found = gesture >= 0;
  return d;
}

TEST(EvalTally, ViewsAreCountedInTheBandOfTheShareOfTheHandSeen) {
  app::EvalTally t;
  const perception::GestureTruth truth;
  const int grasp = 2, thumb_down = 5;
  t.add(grasp, reading(-1), truth, 0.001, 0.0);          // hidden: not read
  t.add(grasp, reading(grasp), truth, 0.001, 0.0999);    // still under 10 %
  t.add(grasp, reading(grasp), truth, 0.001, 0.1);       // 10 to 25 %
  t.add(thumb_down, reading(grasp), truth, 0.001, 0.3);  // misread: shown, not read
  t.add(thumb_down, reading(thumb_down), truth, 0.001, 0.5);
  t.add(thumb_down, reading(thumb_down), truth, 0.001, 1.0);
  EXPECT_EQ(t.seen_shown[0][grasp], 2);
  EXPECT_EQ(t.seen_read[0][grasp], 1);
  EXPECT_EQ(t.seen_shown[1][grasp], 1);
  EXPECT_EQ(t.seen_read[1][grasp], 1);
  EXPECT_EQ(t.seen_shown[2][thumb_down], 1);
  EXPECT_EQ(t.seen_read[2][thumb_down], 0);
  EXPECT_EQ(t.seen_read[2][grasp], 0);  // a view read as grasp is counted where grasp was shown
  EXPECT_EQ(t.seen_shown[3][thumb_down], 2);
  EXPECT_EQ(t.seen_read[3][thumb_down], 2);
  const nlohmann::json j = t.json();
  ASSERT_EQ(j["by_seen"].size(), 4u);
  EXPECT_DOUBLE_EQ(j["by_seen"][1]["from"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["by_seen"][3]["to"].get<double>(), 1.0);
  EXPECT_EQ(j["by_seen"][0]["samples"], 2);
  EXPECT_EQ(j["by_seen"][0]["read"], 1);
  EXPECT_EQ(j["by_seen"][2]["per_class"]["thumb_down"]["n"], 1);
  EXPECT_EQ(j["by_seen"][3]["read"], 2);
  EXPECT_NE(t.text().find("0 to 10 %: 1/2; 10 to 25 %: 1/1; 25 to 50 %: 0/1; 50 to 100 %: 2/2"),
            std::string::npos)
      << t.text();
}

}  // namespace
