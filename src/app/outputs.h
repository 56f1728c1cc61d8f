// What `pilsim run` writes: trace.tsv, metrics.json and learnt.json, all or nothing.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "app/factory.h"
#include "app/scenario.h"

namespace app {

// metrics.json of one episode (docs/metrics.md)
nlohmann::json metrics_json(const Scenario& sc, const EpisodeSpec& spec,
                            const loop::EpisodeResult& r);
// one numeric metric by its metrics.json name (see metric_names())
double metric_value(const loop::EpisodeResult& r, const std::string& name);

// writes every (name, content) into dir: each to a temporary file first, then all renamed,
// so a failure leaves no half-written output. Throws std::runtime_error naming the path.
void write_files(const std::string& dir,
                 const std::vector<std::pair<std::string, std::string>>& files);
// the same for files that a function writes to the (temporary) path it is given; it returns
// false when it could not. A SIGINT or SIGTERM while the set is written removes the
// temporary files and stops (interrupt.h), or, once all are renamed, stops after them.
using FileWriter = std::function<bool(const std::string& path)>;
void write_outputs(const std::string& dir,
                   const std::vector<std::pair<std::string, FileWriter>>& files);

// a few lines for the terminal
std::string summary_text(const Scenario& sc, const EpisodeSpec& spec, const loop::EpisodeResult& r);

}  // namespace app
