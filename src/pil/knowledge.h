// What a policy has learnt, as plain data, so a second task can start from the first one's
// associations. The JSON form lives in app/ (knowledge_json), which owns file formats.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pil {

struct Knowledge {
  std::string method;
  std::vector<std::string> gestures, actions, hand_states;

  struct TableCell {
    int g, a, h, a_next;
    std::int64_t count, ok;
  };
  struct HistoryCell {
    int g, a, h, a_next, g_next;
    std::int64_t n;
  };
  struct QCell {
    int g, a, h, a_next;
    double q;
  };
  std::vector<TableCell> table;      // the non-zero cells of T (section 3.1)
  std::vector<HistoryCell> history;  // the non-zero counts of the history (section 3.3)
  std::vector<QCell> q;              // the non-zero Q values of the IRL baselines
};

}  // namespace pil
