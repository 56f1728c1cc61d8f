// A sweep's episodes as files (issue 17): each episode's result is written atomically as its
// own JSON file under the sweep's folder, named by method, condition and repetition, so that
// an interrupted or pre-empted job loses at most the episodes in flight (`--resume`), and a
// grid run in shards on several machines is merged (`pilsim merge`) into the same bytes as
// one run. The grid itself is `sweep.json` beside them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/sweep.h"

namespace app {

// what identifies a sweep's grid: every shard of it must agree on all of this
struct SweepGrid {
  std::string scenario;  // the scenario file as given
  std::string world = "symbolic", perception = "oracle";
  std::vector<std::string> methods;
  std::vector<double> rates;
  // the camera's noise scales: when not empty the grid's conditions (rates then unused)
  std::vector<double> noise_scales;
  int reps = 20;
  std::uint64_t seed = 1;
  // shard K of N (1-based) this folder holds; 1/1: all of it
  int shard_k = 1, shard_n = 1;
  // the episodes of the grid, method-major, then condition (rate or noise scale), then
  // repetition
  std::vector<SweepEpisode> cells() const;
};

// the grid a sweep's options run (the scenario file as given is `scenario`)
SweepGrid grid_of(const SweepOptions& opt, const std::string& scenario = "");

// the episode files' folder under a sweep's output folder
std::string episodes_dir(const std::string& out);
// the file name of an episode: METHOD_dRATE_rREP.json ("pil2_d0.600_r07.json"), or in a
// noise-scale grid METHOD_nSCALE_rREP.json ("pil2_n3.000_r07.json")
std::string episode_file_name(const SweepEpisode& e);

// writes one episode's file atomically (a temporary name, then a rename); throws
// std::runtime_error when it cannot
void write_episode_file(const std::string& dir, const SweepEpisode& e);
// reads one; nothing when the file is absent; throws InputError naming the file when it is
// not an episode file of this cell
std::optional<SweepEpisode> read_episode_file(const std::string& dir, const SweepEpisode& cell);

// sweep.json: the grid
void write_grid(const std::string& out, const SweepGrid& g);
SweepGrid read_grid(const std::string& out);  // throws InputError naming the file

// `pilsim sweep --status DIR`: episodes done, running (a temporary file), failed (an episode
// that threw: a .failed file) and the estimated time left, one line
std::string sweep_status(const std::string& out);

}  // namespace app
