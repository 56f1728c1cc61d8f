// Scenario files: defaults, and bad input named by file, JSON path and expected form.
#include "app/scenario.h"

#include <gtest/gtest.h>

namespace {

using nlohmann::json;

std::string error_of(const json& j) {
  try {
    app::parse_scenario(j, "s.json");
  } catch (const app::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, EmptyObjectGivesThePapersDefaults) {
  const app::Scenario sc = app::parse_scenario(json::object(), "dir/x.json");
  EXPECT_EQ(sc.name, "x");
  EXPECT_EQ(sc.method, "pil2");
  EXPECT_EQ(sc.layout.tables, 3);
  EXPECT_EQ(sc.layout.legs_per_table, 4);
  EXPECT_EQ(sc.vocab.vocab(), pil::Vocabulary::paper());
  EXPECT_DOUBLE_EQ(sc.detector.rate, 1.0);
  EXPECT_EQ(sc.sweep.reps, 20);
  EXPECT_EQ(sc.sweep.rates, (std::vector<double>{0.6, 0.8, 1.0}));
  EXPECT_EQ(sc.sweep.methods.size(), 8u);
  EXPECT_TRUE(sc.expect.empty());
}

TEST(Scenario, UnknownFieldIsNamedWithItsPath) {
  EXPECT_NE(error_of({{"colour", 1}}).find("s.json: /colour: unknown field"), std::string::npos);
  EXPECT_NE(error_of({{"user", {{"palm_probability", 0.5}}}}).find("/user/palm_probability"),
            std::string::npos);
}

TEST(Scenario, BadValuesSayWhatWasExpected) {
  EXPECT_NE(error_of({{"user", {{"palm_prob", 1.5}}}})
                .find("/user/palm_prob: expected a probability in [0, 1], got 1.5"),
            std::string::npos);
  EXPECT_NE(error_of({{"method", "pil3"}}).find("/method: expected pil2"), std::string::npos);
  EXPECT_NE(error_of({{"task", {{"tables", 0}}}}).find("/task/tables: expected an integer"),
            std::string::npos);
  EXPECT_NE(error_of({{"detector", {{"time_s", {3, 1}}}}}).find("/detector/time_s"),
            std::string::npos);
  EXPECT_NE(error_of({{"user", {{"meanings", {{"pointing", {"fly"}}}}}}})
                .find("/user/meanings/pointing: expected action names"),
            std::string::npos);
  EXPECT_NE(error_of({{"expect", {{"learnt", {{{"gesture", "wave"}, {"action", "open"}}}}}}})
                .find("/expect/learnt/0/gesture: expected a gesture"),
            std::string::npos);
}

TEST(Scenario, TheUserMarginOfThePhysicalWorld) {
  EXPECT_DOUBLE_EQ(app::parse_scenario(json::object(), "x.json").physics.user_margin_m, 0.03);
  EXPECT_DOUBLE_EQ(
      app::parse_scenario({{"physics", {{"user_margin_m", 0.0}}}}, "x.json").physics.user_margin_m,
      0.0);
  EXPECT_NE(error_of({{"physics", {{"user_margin_m", -0.01}}}})
                .find("s.json: /physics/user_margin_m: expected a distance in [0, 0.1] m"),
            std::string::npos)
      << error_of({{"physics", {{"user_margin_m", -0.01}}}});
  EXPECT_DOUBLE_EQ(
      app::parse_scenario(json::object(), "x.json").physics.collision_torque_share, 0.2);
  EXPECT_NE(error_of({{"physics", {{"collision_torque_share", 1.5}}}})
                .find("s.json: /physics/collision_torque_share: expected a share of a joint's "
                      "rated torque in [0, 1]"),
            std::string::npos)
      << error_of({{"physics", {{"collision_torque_share", 1.5}}}});
  EXPECT_NE(error_of({{"physics", {{"user_margin_m", "3 cm"}}}}).find("/physics/user_margin_m"),
            std::string::npos);
}

TEST(Scenario, TheUsersHandoverSpot) {
  // docs/physical.md, "Where the palm is": absent = drawn from the seed
  const app::Scenario d = app::parse_scenario(json::object(), "x.json");
  EXPECT_FALSE(d.user.handover_offset_m.has_value());
  EXPECT_DOUBLE_EQ(d.user.handover_spread_m, 0.01);
  const app::Scenario sc = app::parse_scenario(
      {{"user", {{"handover_offset_m", {0.03, -0.02, 0.01}}, {"handover_spread_m", 0}}}},
      "x.json");
  ASSERT_TRUE(sc.user.handover_offset_m.has_value());
  EXPECT_EQ(*sc.user.handover_offset_m, (std::array<double, 3>{0.03, -0.02, 0.01}));
  EXPECT_DOUBLE_EQ(sc.user.handover_spread_m, 0.0);
  for (const json& bad : {json{0.1, 0.0}, json{0.0, 0.0, 0.5}, json{0.0, "up", 0.0}, json(0.02)})
    EXPECT_NE(error_of({{"user", {{"handover_offset_m", bad}}}}).find("s.json: /user/handover_offset_m"),
              std::string::npos)
        << bad.dump() << ": " << error_of({{"user", {{"handover_offset_m", bad}}}});
  EXPECT_NE(error_of({{"user", {{"handover_offset_m", {0.0, 0.0, 0.5}}}}})
                .find("expected [x, y, z] in metres, each within [-0.1, 0.1]"),
            std::string::npos);
  EXPECT_NE(error_of({{"user", {{"handover_spread_m", 0.2}}}})
                .find("/user/handover_spread_m: expected a spread in [0, 0.05] m"),
            std::string::npos);
}

TEST(Scenario, MergedVocabularyAndCustomMeanings) {
  const app::Scenario sc = app::parse_scenario(
      {{"vocabulary", "merged"},
       {"user", {{"meanings", {{"pointing", {"object", "location"}}, {"give_me", {"human"}}}}}}},
      "m.json");
  EXPECT_EQ(sc.vocab.vocab().num_actions(), 3);
  EXPECT_EQ(sc.user.meanings[sc.vocab.vocab().find_gesture("give_me")],
            (std::vector<int>{sc.vocab.vocab().find_action("human")}));
}

TEST(Scenario, ACustomVocabularyWithAnInvalidGazeIsRejected) {
  const json v = {{"actions", {{{"name", "open"}, {"gaze", "sky"}, {"hand", "open"}}}}};
  EXPECT_NE(error_of({{"vocabulary", v}}).find("/vocabulary/actions/0/gaze: expected one of"),
            std::string::npos);
}

TEST(Scenario, ExpectBlockIsParsed) {
  const app::Scenario sc =
      app::parse_scenario({{"expect",
                            {{"all_legs_delivered", true},
                             {"metrics", {{"gestures", {{"max", 40}}}}},
                             {"predictions", {{{"step", 3}, {"gesture", "grasp"}}}},
                             {"rows", {{{"step", 1}, {"action", "object"}, {"feedback", "ok"}}}}}}},
                          "e.json");
  EXPECT_TRUE(sc.expect.all_legs_delivered.value());
  ASSERT_EQ(sc.expect.metrics.size(), 1u);
  EXPECT_EQ(*sc.expect.metrics[0].max, 40);
  EXPECT_EQ(sc.expect.predictions[0].step, 3);
  EXPECT_TRUE(*sc.expect.rows[0].ok);
  EXPECT_NE(error_of({{"expect", {{"metrics", {{"gestures", {{"most", 1}}}}}}}})
                .find("/expect/metrics/gestures/most: unknown field"),
            std::string::npos);
}

}  // namespace

// the camera block and protocol.face_for_feedback (issues 5 and 6)
TEST(Scenario, TheCameraBlockAndFaceForFeedback) {
  const app::Scenario d = app::parse_scenario(nlohmann::json::object(), "d.json");
  EXPECT_EQ(d.camera.width, 640);
  EXPECT_EQ(d.camera.height, 480);
  EXPECT_DOUBLE_EQ(d.camera.hfov_deg, 65.0);
  EXPECT_FALSE(d.face_for_feedback.has_value());
  const app::Scenario c = app::parse_scenario(
      nlohmann::json::parse(R"({"camera": {"width": 320, "height": 240, "hfov_deg": 60,
        "model": "m.yml", "threshold": 0.7, "pointing_threshold": 0.5},
        "protocol": {"face_for_feedback": false}})"),
      "dir/c.json");
  EXPECT_EQ(c.camera.width, 320);
  EXPECT_EQ(c.camera.model, "dir/m.yml");  // relative to the scenario's folder
  EXPECT_DOUBLE_EQ(c.camera.threshold, 0.7);
  EXPECT_DOUBLE_EQ(c.camera.pointing_threshold, 0.5);
  EXPECT_DOUBLE_EQ(d.camera.pointing_threshold, 0.35);
  ASSERT_TRUE(c.face_for_feedback.has_value());
  EXPECT_FALSE(*c.face_for_feedback);
  for (const char* bad : {R"({"camera": {"width": 8}})", R"({"camera": {"hfov_deg": 10}})",
                          R"({"camera": {"threshold": 1.5}})", R"({"camera": {"fov": 60}})",
                          R"({"camera": {"pointing_threshold": 0}})"}) {
    try {
      app::parse_scenario(nlohmann::json::parse(bad), "b.json");
      ADD_FAILURE() << bad << " accepted";
    } catch (const app::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("b.json: /camera/"), std::string::npos) << e.what();
    }
  }
}
