#include "app/episode_files.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/factory.h"
#include "app/interrupt.h"
#include "app/json_reader.h"

namespace app {
namespace fs = std::filesystem;

namespace {

nlohmann::json counters_json(const loop::Counters& c) {
  return {{"instruction_gestures", c.instruction_gestures},
          {"feedback_gestures", c.feedback_gestures},
          {"manipulations", c.manipulations},
          {"action_gazes", c.action_gazes},
          {"face_gazes", c.face_gazes},
          {"discarded", c.discarded},
          {"unseen_gestures", c.unseen_gestures},
          {"early_gestures", c.early_gestures},
          {"misdetections", c.misdetections},
          {"detected_correctly", c.detected_correctly},
          {"predictions_used", c.predictions_used},
          {"predictions_rejected", c.predictions_rejected},
          {"corrections", c.corrections},
          {"invalid_uncorrected", c.invalid_uncorrected},
          {"world_failures", c.world_failures},
          {"ie_s", c.ie_s},
          {"nt_s", c.nt_s},
          {"wait_s", c.wait_s},
          {"legs_total", c.legs_total},
          {"legs_delivered", c.legs_delivered},
          {"legs_lost", c.legs_lost}};
}

loop::Counters counters_from(const nlohmann::json& j) {
  loop::Counters c;
  c.instruction_gestures = j.at("instruction_gestures").get<int>();
  c.feedback_gestures = j.at("feedback_gestures").get<int>();
  c.manipulations = j.at("manipulations").get<int>();
  c.action_gazes = j.at("action_gazes").get<int>();
  c.face_gazes = j.at("face_gazes").get<int>();
  c.discarded = j.at("discarded").get<int>();
  c.unseen_gestures = j.at("unseen_gestures").get<int>();
  c.early_gestures = j.at("early_gestures").get<int>();
  c.misdetections = j.at("misdetections").get<int>();
  c.detected_correctly = j.at("detected_correctly").get<int>();
  c.predictions_used = j.at("predictions_used").get<int>();
  c.predictions_rejected = j.at("predictions_rejected").get<int>();
  c.corrections = j.at("corrections").get<int>();
  c.invalid_uncorrected = j.at("invalid_uncorrected").get<int>();
  c.world_failures = j.at("world_failures").get<int>();
  c.ie_s = j.at("ie_s").get<double>();
  c.nt_s = j.at("nt_s").get<double>();
  c.wait_s = j.at("wait_s").get<double>();
  c.legs_total = j.at("legs_total").get<int>();
  c.legs_delivered = j.at("legs_delivered").get<int>();
  c.legs_lost = j.at("legs_lost").get<int>();
  return c;
}

nlohmann::json leg_json(const LegCounts& l) {
  return {l.leg, l.leg_id, l.delivered, l.rows, l.instruction_gestures, l.feedback_gestures,
          l.rejections, l.manipulations, l.predictions_used, l.predictions_rejected};
}

LegCounts leg_from(const nlohmann::json& j) {
  LegCounts l;
  l.leg = j.at(0).get<int>();
  l.leg_id = j.at(1).get<int>();
  l.delivered = j.at(2).get<bool>();
  l.rows = j.at(3).get<int>();
  l.instruction_gestures = j.at(4).get<int>();
  l.feedback_gestures = j.at(5).get<int>();
  l.rejections = j.at(6).get<int>();
  l.manipulations = j.at(7).get<int>();
  l.predictions_used = j.at(8).get<int>();
  l.predictions_rejected = j.at(9).get<int>();
  return l;
}

// writes text atomically: a temporary name beside the file, then a rename; a SIGINT or
// SIGTERM meanwhile waits until the file is whole (interrupt.h)
void write_atomically(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp";
  Commit commit;
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) throw std::runtime_error(file.string() + ": cannot write: " + ec.message());
}

}  // namespace

std::vector<SweepEpisode> SweepGrid::cells() const {
  std::vector<SweepEpisode> out;
  const bool by_noise = !noise_scales.empty();
  for (const auto& m : methods)
    for (double c : by_noise ? noise_scales : rates)
      for (int rep = 0; rep < reps; ++rep) {
        SweepEpisode e;
        e.method = m;
        e.detection_rate = by_noise ? kMeasured : c;
        e.noise_scale = by_noise ? c : -1.0;
        e.rep = rep;
        e.seed = rep_seed(seed, rep);
        out.push_back(e);
      }
  return out;
}

SweepGrid grid_of(const SweepOptions& opt, const std::string& scenario) {
  SweepGrid grid;
  grid.scenario = scenario;
  grid.world = opt.world;
  grid.perception = opt.perception;
  grid.methods = opt.methods;
  grid.rates = opt.rates;
  grid.noise_scales = opt.noise_scales;
  grid.reps = opt.reps;
  grid.seed = opt.seed;
  grid.shard_k = opt.shard_k;
  grid.shard_n = opt.shard_n;
  return grid;
}

std::string episodes_dir(const std::string& out) { return (fs::path(out) / "episodes").string(); }

std::string episode_file_name(const SweepEpisode& e) {
  char b[160];
  if (e.noise_scale >= 0.0)
    std::snprintf(b, sizeof b, "%s_n%.3f_r%02d.json", e.method.c_str(), e.noise_scale, e.rep);
  else
    std::snprintf(b, sizeof b, "%s_d%.3f_r%02d.json", e.method.c_str(), e.detection_rate, e.rep);
  return b;
}

void write_episode_file(const std::string& dir, const SweepEpisode& e) {
  nlohmann::json j = {{"method", e.method},
                      {"detection_rate", e.detection_rate},
                      {"rep", e.rep},
                      {"seed", e.seed},
                      {"completed", e.completed},
                      {"steps", e.steps},
                      {"wall_s", e.wall_s},
                      {"counters", counters_json(e.counters)}};
  if (e.noise_scale >= 0.0) j["noise_scale"] = e.noise_scale;
  nlohmann::json legs = nlohmann::json::array();
  for (const auto& l : e.legs) legs.push_back(leg_json(l));
  j["legs"] = legs;
  fs::create_directories(dir);
  write_atomically(fs::path(dir) / episode_file_name(e), j.dump() + "\n");
}

std::optional<SweepEpisode> read_episode_file(const std::string& dir, const SweepEpisode& cell) {
  const fs::path file = fs::path(dir) / episode_file_name(cell);
  if (!fs::exists(file)) return std::nullopt;
  const nlohmann::json j = load_json_file(file.string());
  try {
    SweepEpisode e;
    e.method = j.at("method").get<std::string>();
    e.detection_rate = j.at("detection_rate").get<double>();
    e.noise_scale = j.value("noise_scale", -1.0);
    e.rep = j.at("rep").get<int>();
    e.seed = j.at("seed").get<std::uint64_t>();
    e.completed = j.at("completed").get<bool>();
    e.steps = j.at("steps").get<int>();
    e.wall_s = j.at("wall_s").get<double>();
    e.counters = counters_from(j.at("counters"));
    for (const auto& l : j.at("legs")) e.legs.push_back(leg_from(l));
    if (e.method != cell.method || e.detection_rate != cell.detection_rate ||
        e.noise_scale != cell.noise_scale || e.rep != cell.rep || e.seed != cell.seed)
      throw InputError(file.string() + ": an episode of another grid (method " + e.method +
                       ", seed " + std::to_string(e.seed) + ")");
    return e;
  } catch (const nlohmann::json::exception& ex) {
    throw InputError(file.string() + ": not an episode file: " + ex.what());
  }
}

void write_grid(const std::string& out, const SweepGrid& g) {
  nlohmann::json j = {{"scenario", g.scenario}, {"world", g.world},
                      {"perception", g.perception}, {"methods", g.methods},
                      {"rates", g.rates},       {"reps", g.reps},
                      {"seed", g.seed},         {"shard", {g.shard_k, g.shard_n}}};
  if (!g.noise_scales.empty()) j["noise_scales"] = g.noise_scales;
  fs::create_directories(out);
  write_atomically(fs::path(out) / "sweep.json", j.dump(2) + "\n");
}

SweepGrid read_grid(const std::string& out) {
  const std::string file = (fs::path(out) / "sweep.json").string();
  if (!fs::exists(file)) throw InputError(file + ": not found (not a sweep's folder)");
  const nlohmann::json j = load_json_file(file);
  try {
    SweepGrid g;
    g.scenario = j.at("scenario").get<std::string>();
    g.world = j.at("world").get<std::string>();
    g.perception = j.at("perception").get<std::string>();
    g.methods = j.at("methods").get<std::vector<std::string>>();
    g.rates = j.at("rates").get<std::vector<double>>();
    g.noise_scales = j.value("noise_scales", std::vector<double>{});
    g.reps = j.at("reps").get<int>();
    g.seed = j.at("seed").get<std::uint64_t>();
    g.shard_k = j.at("shard").at(0).get<int>();
    g.shard_n = j.at("shard").at(1).get<int>();
    return g;
  } catch (const nlohmann::json::exception& ex) {
    throw InputError(file + ": not a sweep.json: " + ex.what());
  }
}

std::string sweep_status(const std::string& out) {
  const SweepGrid g = read_grid(out);
  const std::string dir = episodes_dir(out);
  int done = 0, running = 0, failed = 0, mine = 0;
  double wall = 0.0;
  const std::vector<SweepEpisode> cells = g.cells();
  for (size_t i = 0; i < cells.size(); ++i) {
    if (static_cast<int>(i % g.shard_n) != g.shard_k - 1) continue;
    ++mine;
    const fs::path f = fs::path(dir) / episode_file_name(cells[i]);
    if (fs::exists(f)) {
      ++done;
      wall += read_episode_file(dir, cells[i])->wall_s;
    } else if (fs::exists(f.string() + ".failed")) {
      ++failed;
    } else if (fs::exists(f.string() + ".running")) {
      ++running;
    }
  }
  char b[256];
  const int left = mine - done - failed;
  if (done > 0)
    std::snprintf(b, sizeof b,
                  "%s: shard %d/%d: %d of %d episodes done, %d running, %d failed; about %.0f s "
                  "of one core left",
                  out.c_str(), g.shard_k, g.shard_n, done, mine, running, failed,
                  wall / done * left);
  else
    std::snprintf(b, sizeof b, "%s: shard %d/%d: 0 of %d episodes done, %d running, %d failed",
                  out.c_str(), g.shard_k, g.shard_n, mine, running, failed);
  return b;
}

}  // namespace app
