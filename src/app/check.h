// `pilsim check`: runs a scenario's episode and compares it with its `expect` block.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/scenario.h"
#include "loop/episode.h"

namespace app {

struct CheckOutcome {
  int checked = 0;
  int missed = 0;
  std::string report;  // one line per expectation: "ok" or "MISS", expected and got
};

// evaluates the expectations of `sc` on an episode result and, for the physical world's
// metrics, on what the world reported (EpisodeRun::world_metrics)
CheckOutcome evaluate(const Scenario& sc, const loop::EpisodeResult& r,
                      const std::vector<std::pair<std::string, double>>& world = {});

}  // namespace app
