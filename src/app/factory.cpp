#include "app/factory.h"

#include "app/knowledge_json.h"

#include <cstdio>

#include <filesystem>
#include <functional>
#include <memory>
#include <streambuf>

#include "app/render_cmd.h"
#include "perception/camera_perception.h"
#include "render/context.h"
#include "render/renderer.h"
#include "vision/gesture_detector.h"
#include "physical/physical_world.h"
#include "pil/chooser.h"
#include "pil/policy.h"
#include "pil/rng.h"
#include "robot/robot_model.h"
#include "sim/sim_world.h"
#include "task/symbolic_world.h"
#include "user/noisy_oracle.h"
#include "user/virtual_user.h"

namespace app {
namespace fs = std::filesystem;

namespace {

// state.jsonl records the trace row (issue 19): each line the physical world writes, a JSON
// object, gets "row" (the trace row under way, 0 before the episode) as its first field
class RowStamp : public std::streambuf {
 public:
  RowStamp(std::ostream& to, std::function<int()> row) : to_(to), row_(std::move(row)) {}

 protected:
  int_type overflow(int_type ch) override {
    if (traits_type::eq_int_type(ch, traits_type::eof())) return traits_type::not_eof(ch);
    const char c = traits_type::to_char_type(ch);
    if (line_start_ && c == '{') {
      to_ << "{\"row\": " << row_() << ", ";
    } else {
      to_.put(c);
    }
    line_start_ = c == '\n';
    return ch;
  }

 private:
  std::ostream& to_;
  std::function<int()> row_;
  bool line_start_ = true;
};

}  // namespace

EpisodeSpec default_spec(const Scenario& sc) {
  EpisodeSpec s;
  s.method = sc.method;
  s.detection_rate = sc.detector.rate;
  s.seed = sc.seed;
  s.world = sc.world;
  s.perception = sc.perception;
  return s;
}

std::uint64_t rep_seed(std::uint64_t base, int rep) {
  std::uint64_t x = base * 0x100000001B3ull + static_cast<std::uint64_t>(rep);
  return pil::splitmix64(x);
}

std::string asset_root() {
  // the working folder when it has the assets, else the source tree
  if (std::filesystem::exists("assets/robots/robin.urdf")) return ".";
  return PILSIM_SOURCE_DIR;
}

std::unique_ptr<Physical> make_physical(const Scenario& sc, std::ostream* dump, bool camera,
                                        std::optional<std::uint64_t> seed,
                                        bool modelled_planning_time) {
  auto p = std::make_unique<Physical>();
  const std::string root = asset_root();
  try {
    p->model = robot::RobotModel::load(root + "/assets/robots/robin.urdf");
    sim::SceneSpec scene;
    scene.legs = sc.layout.tables * sc.layout.legs_per_table;
    scene.physics.rate_hz = sc.physics.rate_hz;
    scene.physics.solver_iterations = sc.physics.solver_iterations;
    scene.physics.grasp_hold_n *= sc.faults.grasp_strength_scale;
    scene.physics.leg_friction_scale = sc.faults.friction_scale;
    scene.obstacles = sc.obstacles;
    if (sc.layout.legs_per_table != 4)
      throw InputError(sc.file + ": /task/legs_per_table: the physical table tops have 4 sockets");
    if (scene.legs > 12)
      throw InputError(sc.file +
                       ": /task/tables: the physical scene's rack holds 12 legs "
                       "(3 tables)");
    if (sc.layout.locations > static_cast<int>(scene.locations.size()))
      throw InputError(sc.file + ": /task/locations: the physical scene has " +
                       std::to_string(scene.locations.size()) + " locations");
    p->sim = std::make_unique<sim::SimWorld>(p->model, scene, root);
    physical::PhysicalOptions o;
    o.dump = dump;
    // the camera perception: while it waits for a gesture the head looks where both the
    // user's face and the hand showing the gesture are in view
    if (camera) o.ready_gaze_target = perception::gesture_gaze_point(scene);
    o.speed_scale = sc.physics.speed_scale;
    o.planner.planner = sc.physics.planner;
    o.planner.time_budget_s = sc.physics.plan_time_s;
    // OMPL's samples come from the episode's seed: the same episode plans the same paths,
    // in a fresh process or after other episodes
    o.planner.seed = pil::Rng::derive(seed.value_or(sc.seed), "planner").next();
    o.user_margin_m = sc.physics.user_margin_m;
    o.collision_torque_share = sc.physics.collision_torque_share;
    o.asset_root = root;
    if (modelled_planning_time) o.plan_check_cost_s = kPlanCheckCostS;
    o.faults.seed = pil::Rng::derive(seed.value_or(sc.seed), "faults").next();
    o.faults.palm_away_prob = sc.faults.palm_away_prob;
    o.faults.palm_away_m = sc.faults.palm_away_m;
    o.faults.handover_error_m = sc.faults.handover_error_m;
    o.faults.knock_over_prob = sc.faults.knock_over_prob;
    // where this user holds out its hand for a handover: its own spot near the scene's
    // nominal point (the scenario's, or drawn from the seed), a little off at each handover
    pil::Rng hr = pil::Rng::derive(seed.value_or(sc.seed), "handover");
    Eigen::Vector3d offset(hr.uniform(-0.05, 0.05), hr.uniform(-0.05, 0.05), hr.uniform(-0.02, 0.03));
    if (const auto& f = sc.user.handover_offset_m) offset = Eigen::Vector3d((*f)[0], (*f)[1], (*f)[2]);
    o.user_palm = [spot = Eigen::Vector3d(scene.user_palm_handover + offset),
                   spread = sc.user.handover_spread_m, hr](int) mutable {
      const double dx = hr.uniform(-spread, spread), dy = hr.uniform(-spread, spread),
                   dz = hr.uniform(-spread, spread);
      return Eigen::Vector3d(spot + Eigen::Vector3d(dx, dy, dz));
    };
    p->world = std::make_unique<physical::PhysicalWorld>(task::TableAssembly(sc.vocab, sc.layout),
                                                         *p->sim, o);
  } catch (const robot::ModelError& e) {
    throw InputError(e.what());
  } catch (const sim::MeshError& e) {
    throw InputError(e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("physical scene: ") + e.what());
  }
  return p;
}

std::string detector_model(const Scenario& sc) {
  if (!sc.camera.model.empty()) return sc.camera.model;
  return asset_root() + "/assets/models/gesture_detector.yml.gz";
}

EpisodeRun run_episode(const Scenario& sc, const EpisodeSpec& spec) {
  if (spec.world != "symbolic" && spec.world != "physical")
    throw InputError(sc.file + ": world '" + spec.world + "': expected symbolic or physical");
  if (spec.perception != "oracle" && spec.perception != "camera")
    throw InputError(sc.file + ": perception '" + spec.perception +
                     "': expected oracle or camera");
  if (spec.perception == "camera" && spec.world != "physical")
    throw InputError(sc.file +
                     ": perception camera: the head camera sees the physical world (--world "
                     "physical)");

  // every random choice of the episode comes from its seed, one stream per part
  std::unique_ptr<task::SymbolicWorld> symbolic;
  const loop::Episode* episode_ptr = nullptr;  // for the rows of state.jsonl
  std::unique_ptr<RowStamp> state_stamp;
  std::unique_ptr<std::ostream> state_out;
  std::unique_ptr<Physical> phys;
  task::World* world = nullptr;
  if (spec.world == "symbolic") {
    symbolic =
        std::make_unique<task::SymbolicWorld>(task::TableAssembly(sc.vocab, sc.layout), sc.timing);
    world = symbolic.get();
  } else {
    if (spec.dump_state) {
      state_stamp = std::make_unique<RowStamp>(*spec.dump_state, [&episode_ptr] {
        return episode_ptr ? static_cast<int>(episode_ptr->progress().trace.size()) + 1 : 0;
      });
      state_out = std::make_unique<std::ostream>(state_stamp.get());
    }
    phys = make_physical(sc, state_out.get(), spec.perception == "camera", spec.seed,
                         spec.modelled_planning_time);
    world = phys->world.get();
  }
  user::DetectorModel det = sc.detector;
  det.rate = spec.detection_rate;
  user::NoisyOracle oracle(det, sc.vocab.vocab().num_gestures(),
                           pil::Rng::derive(spec.seed, "detector"));
  task::Perception* perception = &oracle;
  // the renderer, for the camera perception and the image dumps: one context for both, made
  // before the episode starts so that a machine without EGL fails at once
  std::unique_ptr<render::HeadlessContext> context;
  std::unique_ptr<render::Renderer> renderer;
  if (spec.perception == "camera" || !spec.dump_images.empty()) {
    if (!phys)
      throw InputError("--dump-images: images come from the physical world (--world physical)");
    context = render::HeadlessContext::create();
    renderer = std::make_unique<render::Renderer>(asset_root());
  }
  std::unique_ptr<vision::GestureDetector> detector;
  std::unique_ptr<perception::CameraPerception> camera;
  if (spec.perception == "camera") {
    // errors name the scenario field that named the model, if one did
    const std::string model = detector_model(sc);
    const std::string field = sc.camera.model.empty() ? "" : sc.file + ": /camera/model: ";
    try {
      vision::DetectorOptions o;
      o.confidence_threshold = sc.camera.threshold;
      o.pointing_threshold = sc.camera.pointing_threshold;
      o.table_height = phys->sim->scene().table_height;
      o.face_W = phys->sim->scene().user_face;  // where the robot looks for the user's face
      detector =
          std::make_unique<vision::GestureDetector>(vision::GestureDetector::load(model, o));
    } catch (const vision::ModelError& e) {
      throw InputError(field + e.what());
    }
    perception::CameraPerceptionOptions co;
    co.K = intrinsics(sc);
    co.time_min_s = sc.detector.time_min_s;
    co.time_max_s = sc.detector.time_max_s;
    co.sensor = sc.camera.sensor;
    try {
      camera = std::make_unique<perception::CameraPerception>(
          sc.vocab, *phys->world, *phys->sim, *renderer, *detector,
          pil::Rng::derive(spec.seed, "camera"), co);
    } catch (const std::invalid_argument& e) {
      throw InputError(sc.file + ": /vocabulary: " + e.what());
    }
    // the handover pose comes from the palm the head camera sees
    phys->world->set_palm_eyes([&](const Eigen::Vector3d& held, const Eigen::Vector3d& expected) {
      return camera->locate_palm(held, expected);
    });
    perception = camera.get();
  }
  user::VirtualUser person(sc.vocab, sc.user, pil::Rng::derive(spec.seed, "user"));
  pil::RngChooser chooser(pil::Rng::derive(spec.seed, "policy"));
  auto policy = pil::make_policy(spec.method, sc.vocab.vocab(), chooser, sc.user.meanings);
  if (spec.start) {
    try {
      policy->load(*spec.start);
    } catch (const std::invalid_argument& e) {
      throw InputError((spec.start_name.empty() ? sc.file + ": /learnt: " + sc.learnt_file
                                                : spec.start_name) +
                       ": learnt associations: " + e.what());
    }
  }

  loop::EpisodeConfig protocol = sc.protocol;
  protocol.face_for_feedback = sc.face_for_feedback.value_or(spec.perception == "camera");
  loop::Episode episode(sc.vocab, *world, *perception, person, *policy, protocol);
  episode_ptr = &episode;
  episode.set_timeline(spec.timeline);
  std::unique_ptr<ImageDumper> images;
  if (!spec.dump_images.empty()) {
    images = std::make_unique<ImageDumper>(sc, *renderer, spec.dump_images);
    // every image is named by the trace row under way and the phase (issue 19), and listed
    // with its event in the timeline
    const auto written = [&](const std::string& stem, std::initializer_list<const char*> views) {
      std::vector<std::string> files;
      for (const char* view : views)
        for (const char* kind : {"rgb", "depth", "ids"})
          files.push_back(stem + view + "_" + kind + ".png");
      episode.images_written(files);
    };
    if (camera)  // what the detector saw, with what it made of it
      camera->on_view([&, row = -1, n = 0](const perception::GestureView& view,
                                           const vision::HandDetection& d) mutable {
        const int now_row = static_cast<int>(episode.progress().trace.size()) + 1;
        if (now_row != row) row = now_row, n = 0;
        char stem[128];
        if (view.truth.held_out)  // the handover: only the palm is looked for
          std::snprintf(stem, sizeof stem, "step_%04d_handover_%d_palm_%s", row, ++n,
                        d.hand_found ? "found" : "not_found");
        else
          std::snprintf(stem, sizeof stem, "step_%04d_seen_%d_%s_as_%s", row, ++n,
                        sim::gesture_name(view.truth.gesture), vision::gesture_name(d.gesture));
        images->dump_frame(view.frame, stem);
        written(stem, {""});
      });
    episode.set_observer([&](int step, const std::string& phase) {
      char stem[64];
      std::snprintf(stem, sizeof stem, "step_%04d_%s", step, phase.c_str());
      images->dump(*phys->sim, stem);
      written(stem, {"_head", "_overview"});
    });
  }
  EpisodeRun run;
  run.result = episode.run();
  episode_ptr = nullptr;
  run.learnt = policy->knowledge();
  if (phys) {
    run.world_metrics = {{"sim_time_s", phys->sim->time()},
                         {"physics_steps", static_cast<double>(phys->sim->steps())},
                         {"contacts_robot_table", phys->sim->contacts_robot_table()},
                         {"contacts_robot_user", phys->sim->contacts_robot_user()},
                         {"contacts_robot_self", phys->sim->contacts_robot_self()},
                         {"plan_queries", phys->world->plan_stats().queries},
                         {"plan_searches", phys->world->plan_stats().searches},
                         {"plan_failures", phys->world->plan_stats().failures},
                         {"plan_rechecks", phys->world->plan_stats().rechecks},
                         {"plan_replans", phys->world->plan_stats().replans},
                         {"motions_blocked", phys->world->plan_stats().blocked},
                         {"max_tracking_error_rad", phys->world->max_tracking_error()},
                         {"max_external_torque_share", phys->world->max_external_torque_share()},
                         {"nt_plan_s", phys->world->nt_plan_s()},
                         {"nt_exec_s", phys->world->nt_exec_s()}};
    const physical::HandoverStats& h = phys->world->handover_stats();
    run.world_metrics.push_back({"handovers", h.handovers});
    run.world_metrics.push_back({"handover_palms_seen", h.palms_seen});
    run.world_metrics.push_back({"handover_palms_missed", h.palms_missed});
    run.world_metrics.push_back(
        {"handover_palm_error_mean_m", h.palms_seen > 0 ? h.palm_error_sum_m / h.palms_seen : 0.0});
    run.world_metrics.push_back({"handover_palm_error_max_m", h.palm_error_max_m});
    // what Bullet decided (issue 14)
    const physical::OutcomeStats& f = phys->world->outcome_stats();
    run.world_metrics.push_back({"handovers_failed", f.handovers_failed});
    run.world_metrics.push_back({"placements_failed", f.placements_failed});
    run.world_metrics.push_back({"legs_dropped", f.legs_dropped});
    run.world_metrics.push_back({"legs_regrasped", f.legs_regrasped});
    run.world_metrics.push_back({"legs_knocked", f.legs_knocked});
    run.world_metrics.push_back({"palms_moved_away", f.palms_moved_away});
    run.world_metrics.push_back({"grip_slips", phys->sim->grip_slips()});
    run.world_metrics.push_back({"user_drops", phys->sim->user_drops()});
  }
  return run;
}

// the default scenario, from the working folder or else from the source tree
std::string default_scenario() {
  const std::string rel = "assets/scenes/table_assembly.json";
  if (fs::exists(rel)) return rel;
  return (fs::path(PILSIM_SOURCE_DIR) / rel).string();
}

// the learnt associations an episode starts from: `file` if given, else the scenario's
// `learnt` field; nullptr when neither names one. Errors name what pointed at the file.
const pil::Knowledge* start_from(const Scenario& sc, const std::string& file,
                                 pil::Knowledge& storage) {
  const std::string path = file.empty() ? sc.learnt_file : file;
  if (path.empty()) return nullptr;
  try {
    storage = load_knowledge(path);
  } catch (const InputError& e) {
    throw InputError((file.empty() ? sc.file + ": /learnt" : std::string("--learnt")) + ": " +
                     e.what());
  }
  return &storage;
}


}  // namespace app
