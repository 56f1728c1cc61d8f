// The user study of section 4.3, staged as it was run: participants with their own seeds
// and habits, divided into two groups by which behaviour they meet first, each assembling
// one table with the reactive robot and one with the proactive robot, each assembly from an
// empty T. `pilsim sweep` runs it for a scenario with a `study` block and writes table 2.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/figure.h"
#include "app/scenario.h"
#include "loop/episode.h"

namespace app {

struct StudyOptions {
  int jobs = 1;
  std::uint64_t seed = 1;  // participant p's seed is rep_seed(seed, p)
  bool progress = false;
};

// one assembly of one participant
struct StudyAssembly {
  int participant = 0;
  int group = 1;                // 1: reactive first; 2: proactive first
  int order = 1;                // the participant's first or second assembly
  std::string behaviour;        // "reactive" or "proactive"
  std::string method;           // the policy behind the behaviour
  std::uint64_t seed = 0;       // the assembly's episode seed
  user::UserProfile habits;     // the participant's profile (its own habits)
  loop::Counters counters;
  bool completed = false;
};

// a row of the paper's table 2
struct Table2Row {
  int group = 1;
  std::string behaviour;
  int participants = 0;
  double gestures_mean = 0.0, gestures_sd = 0.0;
  double actions_mean = 0.0, actions_sd = 0.0;
};

struct StudyResult {
  std::vector<StudyAssembly> assemblies;  // participant-major, then order
  std::vector<Table2Row> table2;          // group 1 reactive, proactive; group 2 the same
  std::vector<SummaryRow> summary;        // per behaviour over all participants
};

// the participant's habits: the scenario's user with palm_prob, thumb_up_when_right,
// early_gesture_prob and unseen_prob drawn from the participant's seed (study.habits)
user::UserProfile participant_habits(const Scenario& sc, std::uint64_t participant_seed);

StudyResult run_study(const Scenario& sc, const StudyOptions& opt);

// results.csv: one row per assembly
std::string study_csv(const StudyResult& r);
// table2.json: the rows of table 2; table2.md: the same as a Markdown table
nlohmann::ordered_json table2_json(const StudyResult& r);
std::string table2_md(const StudyResult& r);

}  // namespace app
