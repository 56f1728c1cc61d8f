#include "app/sweep.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "app/episode_files.h"
#include "app/factory.h"
#include "app/interrupt.h"

namespace app {
namespace {

void draw_progress(int done, int total) {
  const int width = 40;
  const int filled = total ? done * width / total : width;
  std::fprintf(stderr, "\r  [%.*s%*s] %d/%d episodes", filled,
               "########################################", width - filled, "", done, total);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace

std::string condition_label(double detection_rate, double noise_scale) {
  char buf[64];
  if (noise_scale >= 0.0)
    std::snprintf(buf, sizeof buf, "noise scale %.2f", noise_scale);
  else
    std::snprintf(buf, sizeof buf, "d = %.2f", detection_rate);
  return buf;
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

void mean_sd(const std::vector<double>& v, double& mean, double& sd) {
  mean = sd = 0.0;
  if (v.empty()) return;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  if (v.size() < 2) return;
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
}

void run_parallel(std::size_t n, int jobs, bool progress,
                  const std::function<void(std::size_t)>& work_on, int progress_lines) {
  const auto t0 = std::chrono::steady_clock::now();
  // workers take items by index; each writes only its own slot
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::mutex progress_mutex, error_mutex;
  std::exception_ptr error;
  auto work = [&] {
    for (size_t i = next++; i < n; i = next++) {
      try {
        work_on(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
      const int k = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        draw_progress(k, static_cast<int>(n));
      } else if (progress_lines > 0 && (k % progress_lines == 0 || k == static_cast<int>(n))) {
        // in a batch job: a line now and then, with the time left at the pace so far
        std::lock_guard<std::mutex> lock(progress_mutex);
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr, "pilsim sweep: %d/%zu episodes, %.0f s, about %.0f s left\n", k, n, s,
                     s / k * (static_cast<double>(n) - k));
        std::fflush(stderr);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::max(1, jobs); ++j) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

SweepResult run_sweep(const Scenario& sc, const SweepOptions& opt) {
  const std::vector<SweepEpisode> cells = grid_of(opt).cells();
  SweepResult out;
  for (size_t i = 0; i < cells.size(); ++i)
    if (static_cast<int>(i % static_cast<size_t>(opt.shard_n)) == opt.shard_k - 1)
      out.episodes.push_back(cells[i]);

  namespace fs = std::filesystem;
  run_parallel(
      out.episodes.size(), opt.jobs, opt.progress,
      [&](std::size_t i) {
        SweepEpisode& e = out.episodes[i];
        if (!opt.episodes_dir.empty() && opt.resume)
          if (auto done = read_episode_file(opt.episodes_dir, e)) {
            e = *done;
            return;
          }
        const fs::path file =
            opt.episodes_dir.empty() ? fs::path() : fs::path(opt.episodes_dir) / episode_file_name(e);
        if (!file.empty()) {
          fs::create_directories(opt.episodes_dir);
          fs::remove(file.string() + ".failed");
          std::ofstream(file.string() + ".running").put('\n');
        }
        const auto t0 = std::chrono::steady_clock::now();
        try {
          // a noise-scale cell sees through its own sensor; a rate cell sets the oracle's d
          Scenario own;
          const Scenario* cell_sc = &sc;
          if (e.noise_scale >= 0.0) {
            own = sc;
            own.camera.sensor.noise_scale = e.noise_scale;
            cell_sc = &own;
          }
          EpisodeSpec spec = default_spec(*cell_sc);
          spec.method = e.method;
          if (e.noise_scale < 0.0) spec.detection_rate = e.detection_rate;
          spec.seed = e.seed;
          spec.world = opt.world;
          spec.perception = opt.perception;
          spec.start = opt.start;
          // NT's planning part from the checks made, not the wall clock: the same bytes on
          // every machine, in every shard
          spec.modelled_planning_time = true;
          const EpisodeRun run = run_episode(*cell_sc, spec);
          e.counters = run.result.counters;
          e.steps = static_cast<int>(run.result.trace.size());
          e.completed = run.result.completed;
          e.legs = learning_curve(run.result.trace);
          e.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        } catch (const std::exception& ex) {
          if (!file.empty()) {
            fs::remove(file.string() + ".running");
            std::ofstream(file.string() + ".failed") << ex.what() << '\n';
          }
          throw;
        }
        if (!file.empty()) {
          write_episode_file(opt.episodes_dir, e);
          fs::remove(file.string() + ".running");
          stop_if_interrupted_and_no_commit(interrupt_note_or("no output written"));
        }
      },
      opt.progress_lines);

  if (opt.shard_n == 1)
    out.summary = summarize(out.episodes, opt.methods, opt.rates, opt.reps, opt.noise_scales);
  return out;
}

std::vector<SummaryRow> summarize(const std::vector<SweepEpisode>& episodes,
                                  const std::vector<std::string>& methods,
                                  const std::vector<double>& rates, int reps,
                                  const std::vector<double>& noise_scales) {
  // summary per (method, condition), in input order
  std::vector<SummaryRow> summary;
  const bool by_noise = !noise_scales.empty();
  const std::vector<double>& conditions = by_noise ? noise_scales : rates;
  size_t i = 0;
  for (const auto& m : methods)
    for (double c : conditions) {
      SummaryRow row;
      row.method = m;
      row.detection_rate = by_noise ? kMeasured : c;
      row.noise_scale = by_noise ? c : -1.0;
      std::vector<double> g, a, ie, nt, rad, measured;
      for (int rep = 0; rep < reps; ++rep, ++i) {
        const SweepEpisode& e = episodes.at(i);
        g.push_back(e.counters.gestures());
        a.push_back(e.counters.robot_actions());
        ie.push_back(e.counters.ie_s);
        nt.push_back(e.counters.nt_s);
        rad.push_back(e.counters.rad());
        measured.push_back(e.counters.detection_rate_measured());
        row.completed += e.completed ? 1 : 0;
      }
      row.episodes = reps;
      double sd_unused;
      mean_sd(g, row.gestures_mean, row.gestures_sd);
      mean_sd(a, row.actions_mean, row.actions_sd);
      mean_sd(ie, row.ie_mean, sd_unused);
      mean_sd(nt, row.nt_mean, sd_unused);
      mean_sd(rad, row.rad_mean, sd_unused);
      mean_sd(measured, row.measured_mean, row.measured_sd);
      summary.push_back(row);
    }
  return summary;
}

std::string counters_csv_columns() {
  return "gestures,instruction_gestures,feedback_gestures,robot_actions,manipulations,"
         "action_gazes,face_gazes,predictions_used,predictions_rejected,corrections,"
         "misdetections,discarded,unseen_gestures,early_gestures,legs_delivered,legs_total,"
         "ie_s,nt_s,rad";
}

std::string counters_csv(const loop::Counters& c) {
  std::ostringstream s;
  s << c.gestures() << ',' << c.instruction_gestures << ',' << c.feedback_gestures << ','
    << c.robot_actions() << ',' << c.manipulations << ',' << c.action_gazes << ','
    << c.face_gazes << ',' << c.predictions_used << ',' << c.predictions_rejected << ','
    << c.corrections << ',' << c.misdetections << ',' << c.discarded << ','
    << c.unseen_gestures << ',' << c.early_gestures << ',' << c.legs_delivered << ','
    << c.legs_total << ',' << fmt(c.ie_s) << ',' << fmt(c.nt_s) << ',' << fmt(c.rad());
  return s.str();
}

namespace {
bool noise_grid(const SweepResult& r) {
  return !r.episodes.empty() && r.episodes.front().noise_scale >= 0.0;
}
}  // namespace

std::string results_csv(const SweepResult& r) {
  std::ostringstream s;
  const bool by_noise = noise_grid(r);
  s << "method," << (by_noise ? "noise_scale" : "detection_rate") << ",rep,seed,completed,steps,"
    << counters_csv_columns() << ",detection_rate_measured\n";
  for (const auto& e : r.episodes)
    s << e.method << ',' << fmt(by_noise ? e.noise_scale : e.detection_rate) << ',' << e.rep << ',' << e.seed << ','
      << (e.completed ? 1 : 0) << ',' << e.steps << ',' << counters_csv(e.counters) << ','
      << fmt(e.counters.detection_rate_measured()) << '\n';
  return s.str();
}

nlohmann::json summary_json(const SweepResult& r) {
  nlohmann::json arr = nlohmann::json::array();
  auto round6 = [](double v) { return std::round(v * 1e6) / 1e6; };
  const bool by_noise = noise_grid(r);
  for (const auto& row : r.summary) {
    nlohmann::json o = {{"method", row.method}};
    // a noise-scale grid's condition, and the detection rate its episodes measured
    if (by_noise)
      o.update({{"noise_scale", row.noise_scale},
                {"detection_rate_measured_mean", round6(row.measured_mean)},
                {"detection_rate_measured_sd", round6(row.measured_sd)}});
    else
      o["detection_rate"] = row.detection_rate;
    o.update({{"episodes", row.episodes},
                   {"completed", row.completed},
                   {"gestures_mean", round6(row.gestures_mean)},
                   {"gestures_sd", round6(row.gestures_sd)},
                   {"actions_mean", round6(row.actions_mean)},
                   {"actions_sd", round6(row.actions_sd)},
                   {"ie_s_mean", round6(row.ie_mean)},
                   {"nt_s_mean", round6(row.nt_mean)},
                   {"rad_mean", round6(row.rad_mean)}});
    arr.push_back(o);
  }
  return arr;
}

}  // namespace app
