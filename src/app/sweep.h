// `pilsim sweep`: the experiment of section 4.1 (figure 4): every method at every detection
// rate, `reps` repetitions each, in parallel, with the same results for any number of jobs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/figure.h"
#include "app/learning.h"
#include "app/scenario.h"
#include "loop/episode.h"
#include "pil/knowledge.h"

namespace app {

struct SweepOptions {
  std::vector<std::string> methods;
  std::vector<double> rates;
  int reps = 20;
  int jobs = 1;
  std::uint64_t seed = 1;
  // the world and perception of every episode (issue 17; section 4.1 is symbolic + oracle)
  std::string world = "symbolic", perception = "oracle";
  // shard K of N (1-based): the episodes i of the grid with i % N == K - 1
  int shard_k = 1, shard_n = 1;
  // when set, each episode's result is written there as its own file (episode_files.h),
  // and with `resume` an episode whose file is there is read, not run again
  std::string episodes_dir;
  bool resume = false;
  bool progress = false;                  // draw a progress bar on stderr
  int progress_lines = 0;                 // else, when > 0: one line per this many episodes
  const pil::Knowledge* start = nullptr;  // learnt associations every episode starts from
};

struct SweepEpisode {
  std::string method;
  double detection_rate = 0.0;
  int rep = 0;
  std::uint64_t seed = 0;
  loop::Counters counters;
  int steps = 0;
  bool completed = false;
  std::vector<LegCounts> legs;  // the episode's learning curve (learning.h), in its own slot
  double wall_s = 0.0;          // the wall-clock time it took (not in results.csv)
};

struct SweepResult {
  std::vector<SweepEpisode> episodes;  // method-major, then rate, then repetition
  std::vector<SummaryRow> summary;     // one row per (method, rate), in the same order
};

// runs the options' shard of the grid (all of it for 1/1); the summary only for the whole grid
SweepResult run_sweep(const Scenario& sc, const SweepOptions& opt);
// the summary rows of a whole grid's episodes (method-major, then rate, then repetition)
std::vector<SummaryRow> summarize(const std::vector<SweepEpisode>& episodes,
                                  const std::vector<std::string>& methods,
                                  const std::vector<double>& rates, int reps);

// calls work_on(i) for every i < n on `jobs` threads (items taken in order, each call
// writing only its own slot), with a progress bar on stderr; rethrows the first exception
void run_parallel(std::size_t n, int jobs, bool progress,
                  const std::function<void(std::size_t)>& work_on, int progress_lines = 0);
// the counters of one episode as CSV columns (the header, then the values)
std::string counters_csv_columns();
std::string counters_csv(const loop::Counters& c);
// a number as the CSV files write it ("%.6f")
std::string fmt(double v);
// mean and sample standard deviation (sd 0 for fewer than two values)
void mean_sd(const std::vector<double>& v, double& mean, double& sd);

// results.csv: one row per episode
std::string results_csv(const SweepResult& r);
// summary.json: an array of the summary rows
nlohmann::json summary_json(const SweepResult& r);

}  // namespace app
