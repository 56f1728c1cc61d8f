// Benchmarks of issue 3: physics steps per second for the full scene (simulated seconds per
// wall second = steps/s / 240), and the wall time of a 3-table physical episode.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "app/factory.h"
#include "app/scenario.h"
#include "loop/episode.h"
#include "physical/physical_world.h"
#include "pil/policy.h"
#include "robot/robot_model.h"
#include "user/noisy_oracle.h"
#include "user/virtual_user.h"

namespace {

const robot::RobotModel& robin() {
  static const robot::RobotModel m =
      robot::RobotModel::load(app::asset_root() + "/assets/robots/robin.urdf");
  return m;
}

// the full scene at 240 Hz, the scene's solver iterations (20; 50 before issue 16): Robin
// holding still, 12 legs, the user; once at rest the legs and Robin's branches sleep
void BM_PhysicsStepFullScene(benchmark::State& st) {
  sim::SceneSpec scene;
  sim::SimWorld w(robin(), scene, app::asset_root());
  physical::PhysicalWorld pw(task::TableAssembly(task::TaskVocabulary::paper(), {3, 4, 2}), w);
  for (auto _ : st) w.step();
  st.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["sim_s_per_wall_s"] = benchmark::Counter(
      static_cast<double>(st.iterations()) / scene.physics.rate_hz, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsStepFullScene)->Unit(benchmark::kMicrosecond);

// issue 16: the step while Robin works, which sleeping cannot skip: the left hand holds leg 0
// (grasped from the rack by the physical world, its fingers in contact with it), the left arm
// sways every joint by +-0.15 rad at 0.5 Hz and the head turns, 12 legs and the user in the
// scene; 240 Hz, the solver's iterations as the argument (the scene's default among them)
void BM_PhysicsStepArmMovingWithLeg(benchmark::State& st) {
  sim::SceneSpec scene;
  scene.physics.solver_iterations = static_cast<int>(st.range(0));
  sim::SimWorld w(robin(), scene, app::asset_root());
  const task::TaskVocabulary tv = task::TaskVocabulary::paper();
  physical::PhysicalWorld pw(task::TableAssembly(tv, {3, 4, 2}), w);
  if (pw.execute(tv.vocab().find_action("object")).failed ||
      !pw.execute(tv.vocab().find_action("close")).effect.grasped) {
    st.SkipWithError("the hand did not grasp leg 0");
    return;
  }
  const Eigen::VectorXd q0 = w.targets();
  std::vector<int> dofs;
  for (const char* j : {"left_a1", "left_a2", "left_a3", "left_a4", "left_a5", "left_a6",
                        "left_a7", "neck_yaw"})
    dofs.push_back(robin().dof_of(j));
  Eigen::VectorXd q = q0, qd = Eigen::VectorXd::Zero(q0.size());
  long s = 0;
  for (auto _ : st) {
    const double t = static_cast<double>(s++) * w.dt(), wt = 2.0 * M_PI * 0.5;
    for (int d : dofs) {
      q[d] = q0[d] + 0.15 * std::sin(wt * t);
      qd[d] = 0.15 * wt * std::cos(wt * t);
    }
    w.set_targets(q, qd);
    w.step();
  }
  st.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["sim_s_per_wall_s"] = benchmark::Counter(
      static_cast<double>(st.iterations()) / scene.physics.rate_hz, benchmark::Counter::kIsRate);
  st.counters["leg_held"] = w.held_leg() == 0;
  st.counters["self_contact_steps"] = w.contacts_robot_self();
}
BENCHMARK(BM_PhysicsStepArmMovingWithLeg)
    ->ArgName("iterations")
    ->Arg(50)
    ->Arg(20)
    ->Arg(15)
    ->Arg(10)
    ->Unit(benchmark::kMicrosecond);

// one planner check: the acting arm and hand at a configuration against the scene and Robin's
// own body (issue 18: the planner checks a motion every 5 mm of the farthest point's travel)
void BM_CollisionQueryAtRest(benchmark::State& st) {
  sim::SceneSpec scene;
  sim::SimWorld w(robin(), scene, app::asset_root());
  physical::PhysicalWorld pw(task::TableAssembly(task::TaskVocabulary::paper(), {3, 4, 2}), w);
  const Eigen::VectorXd q = w.targets();
  for (auto _ : st) benchmark::DoNotOptimize(w.collision_at(q));
}
BENCHMARK(BM_CollisionQueryAtRest)->Unit(benchmark::kMicrosecond);

// the default scenario end to end in the physical world (3 tables, pil2, oracle perception)
void BM_PhysicalEpisode3Tables(benchmark::State& st) {
  const app::Scenario sc = app::parse_scenario(nlohmann::json::object(), "default.json");
  app::EpisodeSpec spec = app::default_spec(sc);
  spec.world = "physical";
  spec.perception = "oracle";  // the world alone; the camera loop is measured below
  double sim_s = 0;
  for (auto _ : st) {
    const app::EpisodeRun run = app::run_episode(sc, spec);
    for (const auto& [k, v] : run.world_metrics)
      if (k == "sim_time_s") sim_s = v;
    benchmark::DoNotOptimize(run.result.counters.legs_delivered);
  }
  st.counters["sim_time_s"] = sim_s;
}
BENCHMARK(BM_PhysicalEpisode3Tables)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// issue 6: the closed loop from rendered images, the default scenario as it is (3 tables,
// physical world, camera perception): simulated seconds per wall second, and the share of
// wall time the camera perception (posing, rendering, self-filtering, detecting) takes
void BM_ClosedLoopCamera3Tables(benchmark::State& st) {
  const app::Scenario sc = app::load_scenario(app::asset_root() + "/assets/scenes/table_assembly.json");
  const app::EpisodeSpec spec = app::default_spec(sc);
  double sim_s = 0, wall_s = 0;
  int legs = 0, shown = 0;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    const app::EpisodeRun run = app::run_episode(sc, spec);
    wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const auto& [k, v] : run.world_metrics)
      if (k == "sim_time_s") sim_s = v;
    legs = run.result.counters.legs_delivered;
    shown = run.result.counters.gestures();
  }
  st.counters["sim_time_s"] = sim_s;
  st.counters["sim_s_per_wall_s"] = sim_s / wall_s;
  st.counters["legs_delivered"] = legs;
  st.counters["signs_shown"] = shown;
}
BENCHMARK(BM_ClosedLoopCamera3Tables)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// issue 4: planning time per query over the default scenario's moves (median, 95th
// percentile, wall clock), the counts, and the share of NT that planning takes: `query_share`
// the OMPL queries alone, `plan_share` all of nt_plan_s (IK, queries, re-checks, re-plans)
void BM_PlanningQueriesOfTheDefaultEpisode(benchmark::State& st) {
  const task::TaskVocabulary tv = task::TaskVocabulary::paper();
  for (auto _ : st) {
    sim::SceneSpec scene;
    sim::SimWorld w(robin(), scene, app::asset_root());
    physical::PhysicalWorld pw(task::TableAssembly(tv, {3, 4, 2}), w);
    user::NoisyOracle oracle({}, tv.vocab().num_gestures(), pil::Rng::derive(1, "detector"));
    user::VirtualUser person(tv, {}, pil::Rng::derive(1, "user"));
    pil::RngChooser chooser(pil::Rng::derive(1, "policy"));
    auto policy = pil::make_policy("pil2", tv.vocab(), chooser, user::paper_meanings(tv));
    loop::Episode ep(tv, pw, oracle, person, *policy, {});
    const loop::EpisodeResult r = ep.run();
    std::vector<double> q = pw.plan_stats().query_s;
    std::sort(q.begin(), q.end());
    if (q.empty()) continue;
    const physical::PlanStats& ps = pw.plan_stats();
    st.counters["queries"] = static_cast<double>(q.size());
    st.counters["searches"] = ps.searches;
    st.counters["failures"] = ps.failures;
    st.counters["replans"] = ps.replans;
    st.counters["blocked"] = ps.blocked;
    st.counters["median_ms"] = 1e3 * q[q.size() / 2];
    st.counters["p95_ms"] = 1e3 * q[std::min(q.size() - 1, q.size() * 95 / 100)];
    st.counters["query_share"] = ps.planning_s / r.counters.nt_s;
    st.counters["nt_s"] = r.counters.nt_s;
    st.counters["nt_plan_s"] = pw.nt_plan_s();
    st.counters["nt_exec_s"] = pw.nt_exec_s();
    st.counters["plan_share"] = pw.nt_plan_s() / r.counters.nt_s;
    st.counters["contacts_user"] = w.contacts_robot_user();
    st.counters["contacts_table"] = w.contacts_robot_table();
    st.counters["legs"] = r.counters.legs_delivered;
  }
}
BENCHMARK(BM_PlanningQueriesOfTheDefaultEpisode)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
