// `pilsim sweep` and `pilsim merge` (docs/cli.md): the experiment of section 4.1 over any
// world and perception, each episode a file, in shards on a cluster (issue 17), and the user
// study of section 4.3 for a scenario with a `study` block.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace app {

struct SweepArgs {
  std::string scenario, out = "out/sweep", methods, rates;
  std::string noise_scales;  // --noise-scales: the camera perception's conditions
  int reps = 0, jobs = 0;
  std::uint64_t seed = 0;
  bool seed_set = false, quiet = false, methods_set = false, rates_set = false,
       noise_scales_set = false;
  std::string world = "symbolic", perception = "oracle";
  std::string shard;   // "K/N"; "" = the whole grid
  bool resume = false;
  std::string status;  // --status DIR: report on a sweep's folder and stop
};

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out = "out/merged";
  bool quiet = false;
};

int cmd_sweep(const SweepArgs& a);
int cmd_merge(const MergeArgs& a);

}  // namespace app
