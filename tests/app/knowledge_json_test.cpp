// learnt.json: what was learnt, saved and loaded so a second task starts from it.
#include "app/knowledge_json.h"

#include <gtest/gtest.h>

#include "app/json_reader.h"

namespace {

TEST(KnowledgeJson, RoundTripKeepsEveryCell) {
  pil::Knowledge k;
  k.method = "pil2";
  k.gestures = {"pointing", "grasp"};
  k.actions = {"open", "close"};
  k.hand_states = {"free", "occupied"};
  k.table = {{0, 0, 0, 1, 3, 2}, {1, 1, 1, 0, 1, 0}};
  k.history = {{0, 0, 0, 1, 1, 4}};
  k.q = {{1, 0, 1, 1, -0.3}};
  const pil::Knowledge back = app::knowledge_from_json(app::knowledge_to_json(k), "k.json");
  ASSERT_EQ(back.table.size(), 2u);
  EXPECT_EQ(back.table[0].count, 3);
  EXPECT_EQ(back.table[0].ok, 2);
  EXPECT_EQ(back.table[1].a_next, 0);
  ASSERT_EQ(back.history.size(), 1u);
  EXPECT_EQ(back.history[0].n, 4);
  EXPECT_EQ(back.history[0].g_next, 1);
  ASSERT_EQ(back.q.size(), 1u);
  EXPECT_DOUBLE_EQ(back.q[0].q, -0.3);
  EXPECT_EQ(back.gestures, k.gestures);
}

TEST(KnowledgeJson, BadCellsAreNamed) {
  nlohmann::json j = app::knowledge_to_json(
      {"pil2", {"pointing"}, {"open"}, {"free", "occupied"}, {{0, 0, 0, 0, 1, 1}}, {}, {}});
  j["table"][0]["g"] = "wave";
  try {
    app::knowledge_from_json(j, "k.json");
    FAIL() << "accepted an unknown gesture";
  } catch (const app::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("k.json: /table/0/g"), std::string::npos) << e.what();
  }
  j["table"][0]["g"] = "pointing";
  j["table"][0]["ok"] = 5;
  EXPECT_THROW(app::knowledge_from_json(j, "k.json"), app::InputError);
}

}  // namespace
