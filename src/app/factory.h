// The one place that picks and wires the implementations of the seams (architecture.md):
// an episode of a scenario with a method, a detection rate and a seed.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "app/scenario.h"
#include "loop/episode.h"
#include "physical/physical_world.h"
#include "pil/knowledge.h"
#include "robot/robot_model.h"
#include "sim/sim_world.h"

namespace app {

struct EpisodeSpec {
  std::string method;
  double detection_rate = 1.0;
  std::uint64_t seed = 1;
  std::string world = "symbolic";
  std::string perception = "oracle";
  const pil::Knowledge* start = nullptr;  // learnt associations to begin with
  // where `start` came from, for messages ("" = the scenario's `learnt` field)
  std::string start_name;
  std::ostream* dump_state = nullptr;     // physical world: a JSON line per action and gaze
  std::string dump_images;                // physical world: head and overview PNGs per step
  loop::Timeline* timeline = nullptr;     // every event of the episode (timeline.jsonl)
  // physical world: NT's planning part modelled from the checks made, not the wall clock
  // (a sweep's episodes give the same bytes on any machine; physical.md "Durations")
  bool modelled_planning_time = false;
};

// the modelled cost of one collision and margin check of the planner (seconds): the
// benchmark BM_CollisionQueryAtRest's 29 us on the reference machine, rounded up
inline constexpr double kPlanCheckCostS = 30e-6;

struct EpisodeRun {
  loop::EpisodeResult result;
  pil::Knowledge learnt;
  // what only the physical world measures: sim_time_s, contacts_robot_table, ...
  std::vector<std::pair<std::string, double>> world_metrics;
};

// the spec the scenario itself asks for
EpisodeSpec default_spec(const Scenario& sc);

// the folder assets/ is found in: the working folder if it has them, else the source tree
std::string asset_root();

// the physical world's parts, owned together (the sim world refers to the model)
struct Physical {
  robot::RobotModel model;
  std::unique_ptr<sim::SimWorld> sim;
  std::unique_ptr<physical::PhysicalWorld> world;
};

// the physical world of a scenario, Robin at its start pose; throws InputError. With
// `camera`, the ready gaze looks where the user shows gestures (the camera perception). The
// user's handover habit is drawn from `seed` (default: the scenario's).
std::unique_ptr<Physical> make_physical(const Scenario& sc, std::ostream* dump,
                                        bool camera = false,
                                        std::optional<std::uint64_t> seed = std::nullopt,
                                        bool modelled_planning_time = false);

// the gesture detector's model file: the scenario's detector.model, else the shipped one
std::string detector_model(const Scenario& sc);

// runs one episode; throws InputError for a world or perception that cannot be built
EpisodeRun run_episode(const Scenario& sc, const EpisodeSpec& spec);

// the seed of repetition `rep` of a sweep that starts from `base` (the same for every
// method and rate, so methods meet the same users)
std::uint64_t rep_seed(std::uint64_t base, int rep);

// the default scenario, from the working folder or else from the source tree
std::string default_scenario();
// the learnt associations an episode starts from: `file` if given, else the scenario's
// `learnt` field; nullptr when neither names one. Errors name what pointed at the file.
const pil::Knowledge* start_from(const Scenario& sc, const std::string& file,
                                 pil::Knowledge& storage);

}  // namespace app
