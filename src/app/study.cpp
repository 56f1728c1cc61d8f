#include "app/study.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/factory.h"
#include "app/sweep.h"
#include "pil/rng.h"

namespace app {

user::UserProfile participant_habits(const Scenario& sc, std::uint64_t participant_seed) {
  const Scenario::Study& st = *sc.study;
  user::UserProfile p = sc.user;
  pil::Rng r = pil::Rng::derive(participant_seed, "habits");
  // how the participant wants its legs: one habit for both of its assemblies
  p.plan.clear();
  p.palm_prob = st.palm_habits[r.below(st.palm_habits.size())];
  auto draw = [&r](const std::array<double, 2>& range) { return r.uniform(range[0], range[1]); };
  p.thumb_up_when_right = draw(st.thumb_up_when_right);
  p.early_gesture_prob = draw(st.early_gesture_prob);
  p.unseen_prob = draw(st.unseen_prob);
  return p;
}

StudyResult run_study(const Scenario& sc, const StudyOptions& opt) {
  const Scenario::Study& st = *sc.study;
  StudyResult out;
  for (int p = 0; p < st.participants; ++p) {
    const std::uint64_t pseed = rep_seed(opt.seed, p);
    const int group = p < st.group_1 ? 1 : 2;
    const user::UserProfile habits = participant_habits(sc, pseed);
    for (int order = 1; order <= 2; ++order) {
      StudyAssembly a;
      a.participant = p + 1;
      a.group = group;
      a.order = order;
      const bool reactive_now = (group == 1) == (order == 1);
      a.behaviour = reactive_now ? "reactive" : "proactive";
      a.method = reactive_now ? st.reactive : st.proactive;
      a.seed = rep_seed(pseed, order);
      a.habits = habits;
      out.assemblies.push_back(std::move(a));
    }
  }

  // each assembly starts from an empty T: no learnt file, a fresh policy (section 4.3)
  run_parallel(out.assemblies.size(), opt.jobs, opt.progress, [&](std::size_t i) {
    StudyAssembly& a = out.assemblies[i];
    Scenario participant = sc;
    participant.user = a.habits;
    EpisodeSpec spec = default_spec(participant);
    spec.method = a.method;
    spec.seed = a.seed;
    const EpisodeRun run = run_episode(participant, spec);
    a.counters = run.result.counters;
    a.completed = run.result.completed;
  });

  // table 2: per group and behaviour; the summary: per behaviour over both groups
  auto row_of = [&](int group, const std::string& behaviour) {
    Table2Row row;
    row.group = group;
    row.behaviour = behaviour;
    std::vector<double> g, a;
    for (const auto& e : out.assemblies)
      if ((group == 0 || e.group == group) && e.behaviour == behaviour) {
        g.push_back(e.counters.gestures());
        a.push_back(e.counters.robot_actions());
      }
    row.participants = static_cast<int>(g.size());
    mean_sd(g, row.gestures_mean, row.gestures_sd);
    mean_sd(a, row.actions_mean, row.actions_sd);
    return row;
  };
  for (int group : {1, 2})
    for (const char* b : {"reactive", "proactive"})
      if (const Table2Row row = row_of(group, b); row.participants > 0) out.table2.push_back(row);
  for (const char* b : {"reactive", "proactive"}) {
    const Table2Row all = row_of(0, b);
    SummaryRow s;
    s.method = b == std::string("reactive") ? st.reactive : st.proactive;
    s.detection_rate = sc.detector.rate;
    s.episodes = all.participants;
    for (const auto& e : out.assemblies) s.completed += e.behaviour == b && e.completed;
    s.gestures_mean = all.gestures_mean, s.gestures_sd = all.gestures_sd;
    s.actions_mean = all.actions_mean, s.actions_sd = all.actions_sd;
    std::vector<double> ie, nt, rad;
    for (const auto& e : out.assemblies)
      if (e.behaviour == b) {
        ie.push_back(e.counters.ie_s);
        nt.push_back(e.counters.nt_s);
        rad.push_back(e.counters.rad());
      }
    double unused;
    mean_sd(ie, s.ie_mean, unused);
    mean_sd(nt, s.nt_mean, unused);
    mean_sd(rad, s.rad_mean, unused);
    out.summary.push_back(s);
  }
  return out;
}

std::string study_csv(const StudyResult& r) {
  std::ostringstream s;
  s << "participant,group,order,behaviour,method,seed,palm_prob,thumb_up_when_right,"
       "early_gesture_prob,unseen_prob,completed,"
    << counters_csv_columns() << '\n';
  for (const auto& a : r.assemblies)
    s << a.participant << ',' << a.group << ',' << a.order << ',' << a.behaviour << ','
      << a.method << ',' << a.seed << ',' << fmt(a.habits.palm_prob) << ','
      << fmt(a.habits.thumb_up_when_right) << ',' << fmt(a.habits.early_gesture_prob) << ','
      << fmt(a.habits.unseen_prob) << ',' << (a.completed ? 1 : 0) << ','
      << counters_csv(a.counters) << '\n';
  return s.str();
}

nlohmann::ordered_json table2_json(const StudyResult& r) {
  auto round3 = [](double v) { return std::round(v * 1e3) / 1e3; };
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (const auto& row : r.table2)
    arr.push_back({{"group", row.group},
                   {"behaviour", row.behaviour},
                   {"participants", row.participants},
                   {"gestures_mean", round3(row.gestures_mean)},
                   {"gestures_sd", round3(row.gestures_sd)},
                   {"actions_mean", round3(row.actions_mean)},
                   {"actions_sd", round3(row.actions_sd)}});
  return arr;
}

std::string table2_md(const StudyResult& r) {
  std::ostringstream s;
  s << "| Group | Behavior | Participants | # Hand gestures μ | σ | # Robot actions μ | σ |\n"
    << "|---|---|---|---|---|---|---|\n";
  char buf[160];
  for (const auto& row : r.table2) {
    std::snprintf(buf, sizeof buf, "| %d | %s | %d | %.1f | %.1f | %.1f | %.1f |\n", row.group,
                  row.behaviour == "reactive" ? "Reactive" : "Proactive", row.participants,
                  row.gestures_mean, row.gestures_sd, row.actions_mean, row.actions_sd);
    s << buf;
  }
  return s.str();
}

}  // namespace app
