// Benchmarks of issue 2: one PIL decision with update after a long history, a 3-table
// symbolic episode, and the default sweep (section 4.1). Run: build/pilsim_bench
#include <benchmark/benchmark.h>

#include "app/allocator.h"

#include "app/factory.h"
#include "app/scenario.h"
#include "app/sweep.h"
#include "pil/pil_policy.h"
#include "pil/policy.h"

namespace {

// pil2 after `range(0)` random updates: propose (anticipation or association), feedback,
// execute, predict
void BM_PilDecisionAfterLongHistory(benchmark::State& st) {
  const pil::Vocabulary v = pil::Vocabulary::paper();
  pil::RngChooser chooser(pil::Rng(1));
  pil::PilPolicy p("pil2", v, chooser, {true, true, true});
  pil::Rng rng(2);
  auto random_state = [&] {
    return pil::State{static_cast<int>(rng.below(4)), static_cast<int>(rng.below(5)),
                      static_cast<int>(rng.below(2))};
  };
  for (int i = 0; i < st.range(0); ++i) {
    const pil::State s = random_state();
    p.begin_state(s);
    const int a = static_cast<int>(rng.below(5));
    p.feedback(s, a, rng.bernoulli(0.4));
    p.executed(s, a);
  }
  const pil::ActionMask all = pil::ActionMask::all(5);
  for (auto _ : st) {
    const pil::State s = random_state();
    p.begin_state(s);
    const pil::Proposal prop = p.propose(s, all);
    p.feedback(s, prop.action, true);
    p.executed(s, prop.action);
    benchmark::DoNotOptimize(p.predict_next_gesture(s, prop.action));
  }
  st.SetLabel("history " + std::to_string(p.history().size()));
}
BENCHMARK(BM_PilDecisionAfterLongHistory)->Arg(1000)->Arg(100000);

// the default scenario: 3 tables, 12 legs, pil2, at d = 0.6 and 1.0
void BM_SymbolicEpisode3Tables(benchmark::State& st) {
  const app::Scenario sc = app::parse_scenario(nlohmann::json::object(), "default.json");
  app::EpisodeSpec spec = app::default_spec(sc);
  spec.detection_rate = static_cast<double>(st.range(0)) / 10.0;
  std::uint64_t seed = 0;
  for (auto _ : st) {
    spec.seed = ++seed;
    benchmark::DoNotOptimize(app::run_episode(sc, spec).result.counters.gestures());
  }
}
BENCHMARK(BM_SymbolicEpisode3Tables)->Arg(6)->Arg(10)->Unit(benchmark::kMicrosecond);

// the default sweep: 8 methods x 3 rates x 20 repetitions = 480 episodes
void BM_DefaultSweep(benchmark::State& st) {
  const app::Scenario sc = app::parse_scenario(nlohmann::json::object(), "default.json");
  app::SweepOptions o;
  o.methods = sc.sweep.methods;
  o.rates = sc.sweep.rates;
  o.reps = sc.sweep.reps;
  o.jobs = static_cast<int>(st.range(0));
  for (auto _ : st) benchmark::DoNotOptimize(app::run_sweep(sc, o).episodes.size());
  st.SetItemsProcessed(st.iterations() * 480);
}
BENCHMARK(BM_DefaultSweep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

// the allocator as pilsim itself sets it (app/allocator.h), so the loop's figures are the
// program's
int main(int argc, char** argv) {
  app::tune_allocator();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
