#include "app/sweep_cmd.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <thread>

#include "app/charts.h"
#include "app/episode_files.h"
#include "app/factory.h"
#include "app/figure.h"
#include "app/interrupt.h"
#include "app/learning.h"
#include "app/outputs.h"
#include "app/stats.h"
#include "app/strict_parse.h"
#include "app/study.h"
#include "app/sweep.h"
#include "pil/policy.h"

namespace app {
namespace {

// "K/N", 1 <= K <= N <= 100000
void parse_shard(const std::string& s, int& k, int& n) {
  const auto slash = s.find('/');
  const auto K = slash == std::string::npos ? std::nullopt : strict_u64(s.substr(0, slash));
  const auto N = slash == std::string::npos ? std::nullopt : strict_u64(s.substr(slash + 1));
  if (!K || !N || *N < 1 || *N > 100000 || *K < 1 || *K > *N)
    throw InputError("--shard: expected K/N with 1 <= K <= N, got '" + s.substr(0, 40) + "'");
  k = static_cast<int>(*K);
  n = static_cast<int>(*N);
}

bool same_grid(const SweepGrid& a, const SweepGrid& b, bool any_shard = false) {
  return a.world == b.world && a.perception == b.perception && a.methods == b.methods &&
         a.rates == b.rates && a.noise_scales == b.noise_scales && a.reps == b.reps && a.seed == b.seed && a.shard_n == b.shard_n &&
         (any_shard || a.shard_k == b.shard_k);
}

// results.csv, summary.json, comparison.md, learning.csv and the figures of a whole grid,
// all or none; the same bytes from one run and from merged shards
void write_sweep_outputs(const std::string& out, const SweepResult& r, std::size_t rates,
                         bool quiet) {
  // paired differences on the shared seeds and the mean learning curves (issue 19)
  const std::vector<Comparison> cmp = compare(r);
  nlohmann::json summary_j = summary_json(r);
  add_comparisons(summary_j, cmp);
  const std::vector<MeanLeg> curves = mean_curves(r);
  const std::string csv = results_csv(r), summary = summary_j.dump(2) + "\n",
                    comparison = comparison_md(r, cmp), learning = mean_curves_csv(curves);
  auto text = [](const std::string& content) {
    return [&content](const std::string& path) {
      std::ofstream o(path, std::ios::binary);
      o << content;
      o.close();
      return static_cast<bool>(o);
    };
  };
  // all or none: the figures are drawn to temporary names with the others
  std::vector<std::pair<std::string, std::function<bool(const std::string&)>>> files{
      {"results.csv", text(csv)},
      {"summary.json", text(summary)},
      {"comparison.md", text(comparison)},
      {"learning.csv", text(learning)},
      {"figure4.png", [&](const std::string& path) {
         if (r.summary.empty() || r.summary.front().noise_scale < 0.0)
           return write_figure4(path, r.summary);
         // a noise-scale grid: each cell at the detection rate its episodes measured
         std::vector<SummaryRow> at_measured = r.summary;
         for (auto& row : at_measured) row.detection_rate = row.measured_mean;
         return write_figure4(path, at_measured, "measured detection rate d");
       }}};
  if (!curves.empty())
    files.push_back({"learning.png",
                     [&](const std::string& path) { return write_learning_png(path, curves); }});
  if (rates == 1)
    files.push_back({"figure4_bars.png", [&](const std::string& path) {
                       return write_figure4_bars(path, r.summary);
                     }});
  write_outputs(out, files);
  if (quiet) return;
  const bool by_noise = !r.summary.empty() && r.summary.front().noise_scale >= 0.0;
  std::printf("%-10s %5s%s  %18s  %18s  %6s\n", "method", by_noise ? "noise" : "d",
              by_noise ? "  measured d" : "", "gestures (mean sd)", "actions (mean sd)", "done");
  for (const auto& row : r.summary) {
    if (by_noise)
      std::printf("%-10s %5.2f  %10.2f", row.method.c_str(), row.noise_scale, row.measured_mean);
    else
      std::printf("%-10s %5.2f", row.method.c_str(), row.detection_rate);
    std::printf("  %10.1f %7.1f  %10.1f %7.1f  %3d/%d\n", row.gestures_mean, row.gestures_sd,
                row.actions_mean, row.actions_sd, row.completed, row.episodes);
  }
}

// the files write_sweep_outputs writes, for the closing line
std::string written(const std::string& out, std::size_t rates) {
  return out + "/{results.csv,summary.json,comparison.md,learning.csv,figure4.png,learning.png" +
         (rates == 1 ? ",figure4_bars.png" : "") + "}";
}

// `pilsim sweep` on a scenario with a `study` block: the user study of section 4.3
int cmd_study(const SweepArgs& a, const Scenario& sc) {
  if (!a.methods.empty() || !a.rates.empty() || a.reps > 0)
    throw InputError(sc.file + ": /study: the user study sets its own behaviours, rate and "
                     "participants; --methods, --rates and --reps do not apply");
  StudyOptions opt;
  opt.jobs =
      a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.seed = a.seed_set ? a.seed : sc.seed;
  opt.progress = !a.quiet && isatty(STDERR_FILENO);
  const StudyResult r = run_study(sc, opt);
  write_files(a.out, {{"results.csv", study_csv(r)},
                      {"summary.json", summary_json({{}, r.summary}).dump(2) + "\n"},
                      {"table2.json", table2_json(r).dump(2) + "\n"},
                      {"table2.md", table2_md(r)}});
  if (!a.quiet) {
    std::cout << table2_md(r);
    std::printf("%zu assemblies of %d participants; wrote %s/{results.csv,summary.json,"
                "table2.json,table2.md}\n",
                r.assemblies.size(), sc.study->participants, a.out.c_str());
  }
  return 0;
}

}  // namespace

int cmd_sweep(const SweepArgs& a) {
  if (!a.status.empty()) {
    std::cout << sweep_status(a.status) << "\n";
    return 0;
  }
  const std::string file = a.scenario.empty() ? default_scenario() : a.scenario;
  Scenario sc = load_scenario(file);
  // section 4.1's experiment runs the symbolic world with the oracle at rate d, whatever
  // world and perception the scenario's own runs use; --world and --perception choose others
  if (a.world != "symbolic" && a.world != "physical")
    throw InputError("--world: expected symbolic or physical, got '" + a.world.substr(0, 40) + "'");
  if (a.perception != "oracle" && a.perception != "camera")
    throw InputError("--perception: expected oracle or camera, got '" +
                     a.perception.substr(0, 40) + "'");
  if (a.perception == "camera" && a.world != "physical")
    throw InputError("--perception camera: the head camera sees the physical world (--world "
                     "physical)");
  sc.world = a.world;
  sc.perception = a.perception;
  if (sc.study) return cmd_study(a, sc);
  SweepOptions opt;
  opt.world = a.world;
  opt.perception = a.perception;
  if (!a.shard.empty()) parse_shard(a.shard, opt.shard_k, opt.shard_n);
  opt.resume = a.resume;
  opt.methods = a.methods_set ? split_list(a.methods, "--methods") : sc.sweep.methods;
  for (const auto& m : opt.methods)
    if (!canonical_method(m))
      throw InputError(std::string("--methods: expected ") + kMethodForms + ", got '" +
                       m.substr(0, 40) + "'");
  if (a.perception == "camera") {
    // the head camera's detection rate is measured, not set: its conditions are noise scales
    if (a.rates_set)
      throw InputError("--rates: the camera perception measures its detection rate; vary the "
                       "camera's noise with --noise-scales instead");
    std::vector<std::string> given;
    if (a.noise_scales_set) given = split_list(a.noise_scales, "--noise-scales");
    if (!a.noise_scales_set) opt.noise_scales = sc.sweep.noise_scales;
    for (const auto& v : given) {
      const auto x = strict_double(v);
      if (!x || !(*x >= 0.0 && *x <= 100.0))
        throw InputError("--noise-scales: expected noise scales in [0, 100], got '" +
                         v.substr(0, 40) + "'");
      opt.noise_scales.push_back(*x);
    }
    if (opt.noise_scales.empty()) opt.noise_scales = {sc.camera.sensor.noise_scale};
    opt.rates = {kMeasured};
  } else if (a.noise_scales_set) {
    throw InputError("--noise-scales: the noise scales are the camera perception's conditions "
                     "(--world physical --perception camera)");
  } else if (!a.rates_set) {
    opt.rates = sc.sweep.rates;
  } else {
    for (const auto& r : split_list(a.rates, "--rates")) {
      const auto d = strict_double(r);
      if (!d || !(*d >= 0.0 && *d <= 1.0))
        throw InputError("--rates: expected detection rates in [0, 1], got '" + r.substr(0, 40) +
                         "'");
      opt.rates.push_back(*d);
    }
  }
  check_out_dir(a.out, "--out");
  opt.reps = a.reps > 0 ? a.reps : sc.sweep.reps;
  opt.jobs =
      a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.seed = a.seed_set ? a.seed : sc.seed;
  opt.progress = !a.quiet && isatty(STDERR_FILENO);
  // episodes as files where they are worth keeping: the full loop, a shard, a resumable
  // sweep (a symbolic sweep of a whole grid takes seconds and keeps them in memory only)
  const bool files = a.world != "symbolic" || a.perception != "oracle" || opt.shard_n > 1 ||
                     opt.resume;
  if (files) opt.episodes_dir = episodes_dir(a.out);
  const SweepGrid grid = grid_of(opt, file);
  {
    const std::size_t n = grid.cells().size();
    const std::size_t mine = n / opt.shard_n + (n % opt.shard_n > std::size_t(opt.shard_k - 1));
    if (!a.quiet && !opt.progress) opt.progress_lines = std::max<int>(1, static_cast<int>(mine / 10));
  }
  // every input checked before anything is written
  pil::Knowledge start;
  opt.start = start_from(sc, "", start);
  if (opt.resume && std::filesystem::exists(std::filesystem::path(a.out) / "sweep.json") &&
      !same_grid(read_grid(a.out), grid))
    throw InputError("--resume: " + a.out + "/sweep.json is another grid (or another shard)");
  if (files) {
    write_grid(a.out, grid);
    // interrupted, the sweep leaves the episodes it finished, whole, for --resume
    static std::string note;
    note = "no output written; the episodes done are in " + episodes_dir(a.out) +
           " (pilsim sweep --resume goes on)";
    set_interrupt_note(note.c_str());
  }


  const auto t0 = std::chrono::steady_clock::now();
  const SweepResult r = run_sweep(sc, opt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (opt.shard_n > 1) {
    if (!a.quiet)
      std::printf("shard %d/%d: %zu episodes in %.2f s with %d jobs; wrote %s/episodes/ "
                  "(pilsim merge combines the shards)\n",
                  opt.shard_k, opt.shard_n, r.episodes.size(), wall, opt.jobs, a.out.c_str());
    return 0;
  }
  const std::size_t conditions = r.summary.size() / opt.methods.size();
  write_sweep_outputs(a.out, r, conditions, a.quiet);
  if (!a.quiet)
    std::printf("%zu episodes in %.2f s with %d jobs; wrote %s\n", r.episodes.size(), wall,
                opt.jobs, written(a.out, conditions).c_str());
  return 0;
}

int cmd_merge(const MergeArgs& a) {
  if (a.dirs.empty()) throw InputError("merge: expected the shards' folders");
  check_out_dir(a.out, "--out");
  SweepGrid grid = read_grid(a.dirs.front());
  std::vector<int> seen(static_cast<std::size_t>(grid.shard_n), 0);
  for (const auto& d : a.dirs) {
    const SweepGrid g = read_grid(d);
    if (!same_grid(g, grid, /*any_shard=*/true))
      throw InputError(d + "/sweep.json: a shard of another grid than " + a.dirs.front());
    if (++seen.at(static_cast<std::size_t>(g.shard_k - 1)) > 1)
      throw InputError(d + ": shard " + std::to_string(g.shard_k) + "/" +
                       std::to_string(g.shard_n) + " given twice");
  }
  // every episode of the grid, from the one folder that holds it
  SweepResult r;
  for (const SweepEpisode& cell : grid.cells()) {
    std::optional<SweepEpisode> found;
    std::string where;
    for (const auto& d : a.dirs)
      if (auto e = read_episode_file(episodes_dir(d), cell)) {
        if (found)
          throw InputError("episode " + episode_file_name(cell) + " is in both " + where +
                           " and " + d);
        found = e;
        where = d;
      }
    if (!found)
      throw InputError("episode " + episode_file_name(cell) + " is missing (not in " +
                       std::to_string(a.dirs.size()) + " folders given)");
    r.episodes.push_back(*found);
  }
  r.summary = summarize(r.episodes, grid.methods, grid.rates, grid.reps, grid.noise_scales);
  const std::size_t conditions =
      grid.noise_scales.empty() ? grid.rates.size() : grid.noise_scales.size();
  write_sweep_outputs(a.out, r, conditions, a.quiet);
  if (!a.quiet)
    std::printf("merged %zu episodes from %zu folders; wrote %s\n", r.episodes.size(),
                a.dirs.size(), written(a.out, conditions).c_str());
  return 0;
}

}  // namespace app
