#include "app/outputs.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "app/interrupt.h"

namespace app {

double metric_value(const loop::EpisodeResult& r, const std::string& name) {
  const loop::Counters& c = r.counters;
  if (name == "gestures") return c.gestures();
  if (name == "instruction_gestures") return c.instruction_gestures;
  if (name == "feedback_gestures") return c.feedback_gestures;
  if (name == "robot_actions") return c.robot_actions();
  if (name == "manipulations") return c.manipulations;
  if (name == "action_gazes") return c.action_gazes;
  if (name == "face_gazes") return c.face_gazes;
  if (name == "ie_s") return c.ie_s;
  if (name == "nt_s") return c.nt_s;
  if (name == "rad") return c.rad();
  if (name == "legs_total") return c.legs_total;
  if (name == "legs_delivered") return c.legs_delivered;
  if (name == "legs_lost") return c.legs_lost;
  if (name == "steps") return static_cast<double>(r.trace.size());
  if (name == "predictions_used") return c.predictions_used;
  if (name == "predictions_rejected") return c.predictions_rejected;
  if (name == "corrections") return c.corrections;
  if (name == "misdetections") return c.misdetections;
  if (name == "discarded") return c.discarded;
  if (name == "unseen_gestures") return c.unseen_gestures;
  if (name == "early_gestures") return c.early_gestures;
  throw std::invalid_argument("unknown metric '" + name + "'");
}

nlohmann::json metrics_json(const Scenario& sc, const EpisodeSpec& spec,
                            const loop::EpisodeResult& r) {
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["method"] = spec.method;
  j["seed"] = spec.seed;
  j["detection_rate"] = spec.detection_rate;  // configured (the oracle's d)
  j["world"] = spec.world;
  j["perception"] = spec.perception;
  j["completed"] = r.completed;
  j["stop_reason"] = r.stop_reason;
  for (const auto& name : metric_names()) {
    const double v = metric_value(r, name);
    if (name == "ie_s" || name == "nt_s" || name == "rad")
      j[name] = v;
    else
      j[name] = static_cast<long long>(v);
  }
  j["detection_rate_measured"] = r.counters.detection_rate_measured();
  j["detected_correctly"] = r.counters.detected_correctly;
  j["wait_s"] = r.counters.wait_s;
  j["episode_s"] = r.counters.ie_s + r.counters.nt_s + r.counters.wait_s;
  j["invalid_uncorrected"] = r.counters.invalid_uncorrected;
  j["world_failures"] = r.counters.world_failures;
  return j;
}

void write_files(const std::string& dir,
                 const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::pair<std::string, FileWriter>> writers;
  for (const auto& [name, content] : files)
    writers.emplace_back(name, [&content = content](const std::string& path) {
      std::ofstream out(path, std::ios::binary);
      out << content;
      out.close();
      return static_cast<bool>(out);
    });
  write_outputs(dir, writers);
}

void write_outputs(const std::string& dir,
                   const std::vector<std::pair<std::string, FileWriter>>& files) {
  namespace fs = std::filesystem;
  const Commit commit;  // a signal now waits until the temporary files are gone or renamed
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the folder (" + ec.message() + ")");
  std::vector<std::pair<fs::path, fs::path>> staged;
  auto cleanup = [&] {
    for (const auto& [tmp, final_path] : staged) fs::remove(tmp, ec);
  };
  for (const auto& [name, write] : files) {
    const fs::path final_path = fs::path(dir) / name;
    const fs::path tmp = fs::path(dir) / ("." + name + ".tmp");
    staged.emplace_back(tmp, final_path);
    if (!write(tmp.string())) {
      cleanup();
      throw std::runtime_error(tmp.string() + ": cannot write");
    }
  }
  if (interrupt_signal()) {
    cleanup();
    stop_if_interrupted("no output written");
  }
  for (const auto& [tmp, final_path] : staged) {
    fs::rename(tmp, final_path, ec);
    if (ec) {
      cleanup();
      throw std::runtime_error(final_path.string() + ": cannot write (" + ec.message() + ")");
    }
  }
  stop_if_interrupted("after the outputs were written in full");
}

std::string summary_text(const Scenario& sc, const EpisodeSpec& spec,
                         const loop::EpisodeResult& r) {
  const loop::Counters& c = r.counters;
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "%s: method %s, d = %.2f, seed %llu, %s world, %s perception\n"
                "  legs delivered %d/%d%s%s\n"
                "  user gestures  %d (%d instructions + %d feedback)\n"
                "  robot actions  %d (%d manipulations + %d action gazes + %d face gazes)\n"
                "  predictions    %d used, %d rejected; %d corrections\n"
                "  IE %.1f s, NT %.1f s, RAD %.3f\n",
                sc.name.c_str(), spec.method.c_str(), spec.detection_rate,
                static_cast<unsigned long long>(spec.seed), spec.world.c_str(),
                spec.perception.c_str(), c.legs_delivered, c.legs_total,
                r.stop_reason.empty() ? "" : " - stopped: ", r.stop_reason.c_str(), c.gestures(),
                c.instruction_gestures, c.feedback_gestures, c.robot_actions(), c.manipulations,
                c.action_gazes, c.face_gazes, c.predictions_used, c.predictions_rejected,
                c.corrections, c.ie_s, c.nt_s, c.rad());
  return buf;
}

}  // namespace app
