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
  // the camera perception's conditions (issue 17): the head camera's noise scales
  // (camera.sensor.noise_scale), the detection rate then measured; empty for the oracle
  std::vector<double> noise_scales;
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
  double detection_rate = 0.0;  // the oracle's rate d; kMeasured in a noise-scale grid
  double noise_scale = -1.0;    // the camera's noise scale; < 0 in a rate grid
  int rep = 0;
  std::uint64_t seed = 0;
  loop::Counters counters;
  int steps = 0;
  bool completed = false;
  std::vector<LegCounts> legs;  // the episode's learning curve (learning.h), in its own slot
  double wall_s = 0.0;          // the wall-clock time it took (not in results.csv)
};

// a sweep's condition is either a detection rate d the oracle is set to (section 4.1) or a
// noise scale of the head camera, whose detection rate is then measured, not set: such
// cells carry kMeasured as their rate
inline constexpr double kMeasured = -1.0;
// "d = 0.60" or "noise scale 3.00"
std::string condition_label(double detection_rate, double noise_scale);

struct SweepResult {
  std::vector<SweepEpisode> episodes;  // method-major, then condition, then repetition
  std::vector<SummaryRow> summary;     // one row per (method, rate), in the same order
};

// runs the options' shard of the grid (all of it for 1/1); the summary only for the whole grid
SweepResult run_sweep(const Scenario& sc, const SweepOptions& opt);
// the summary rows of a whole grid's episodes (method-major, then condition, then
// repetition): a rate grid, or a noise-scale grid when noise_scales is not empty
std::vector<SummaryRow> summarize(const std::vector<SweepEpisode>& episodes,
                                  const std::vector<std::string>& methods,
                                  const std::vector<double>& rates, int reps,
                                  const std::vector<double>& noise_scales = {});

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

// results.csv: one row per episode; its condition column is detection_rate (a rate grid) or
// noise_scale (a noise-scale grid)
std::string results_csv(const SweepResult& r);
// summary.json: an array of the summary rows
nlohmann::json summary_json(const SweepResult& r);

}  // namespace app
