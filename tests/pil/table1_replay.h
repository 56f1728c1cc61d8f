// A replay of the paper's table 1 (section 2.2) through the PIL engine and the task's
// redundancy rule, with the user's intentions and the table's tie-breaks scripted.
#pragma once

#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "pil/pil_policy.h"
#include "task/table_assembly.h"

namespace pil_test {

struct Table1Row {
  int t = 0;
  bool shown = true;  // false: "ranked", a candidate below the accepted one
  std::string g, a, h, e_next, f_next, a_next, g_next;
};

// reads tests/data/table1.tsv (a copy of shared/data/table1.tsv)
inline std::vector<Table1Row> read_table1(const std::string& file) {
  std::ifstream in(file);
  std::vector<Table1Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("t\t", 0) == 0) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t')) f.push_back(cell);
    f.resize(9);
    Table1Row r;
    r.t = std::stoi(f[0]);
    r.shown = f[1] == "shown";
    r.g = f[2], r.a = f[3], r.h = f[4], r.e_next = f[5], r.f_next = f[6], r.a_next = f[7];
    r.g_next = f[8];
    rows.push_back(r);
  }
  return rows;
}

// plays the table's tie-breaks: returns the action the table shows (or the gesture it
// predicts) and records every tie it was asked to break
class ScriptedChooser final : public pil::Chooser {
 public:
  int expected = -1;
  int t = 0;
  std::vector<std::pair<int, std::vector<int>>> action_ties, prediction_ties;
  bool expected_was_tied = true;

  int pick(const std::vector<int>& tied, pil::ChoiceKind kind) override {
    (kind == pil::ChoiceKind::prediction ? prediction_ties : action_ties).push_back({t, tied});
    for (int x : tied)
      if (x == expected) return x;
    expected_was_tied = false;
    return tied.front();
  }
};

}  // namespace pil_test
