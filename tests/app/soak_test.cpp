// Soak (issue 13): many episodes in one process leave resident memory flat, so a long sweep
// or a server-like use never grows without bound. Label `soak`; it prints the figures.
// PILSIM_SOAK_SYMBOLIC (default 1000) and PILSIM_SOAK_PHYSICAL (default 6) set the counts.
#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "app/factory.h"
#include "app/scenario.h"
#include "pil/policy.h"

namespace {

// resident set size of this process, in KiB, after the allocator returned what is free
// (so that fragmentation does not read as growth)
long rss_kib() {
  malloc_trim(0);
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

int count_from_env(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

// runs episodes [from, to) of the scenario, cycling through the paper's methods and rates
void run_episodes(const app::Scenario& sc, const std::string& world, int from, int to) {
  const auto methods = pil::paper_methods();
  const double rates[] = {0.6, 0.8, 1.0};
  for (int i = from; i < to; ++i) {
    app::EpisodeSpec spec = app::default_spec(sc);
    spec.world = world;
    spec.perception = "oracle";
    spec.method = methods[static_cast<size_t>(i) % methods.size()];
    spec.detection_rate = rates[i % 3];
    spec.seed = static_cast<std::uint64_t>(i) + 1;
    const app::EpisodeRun run = app::run_episode(sc, spec);
    ASSERT_GT(run.result.trace.size(), 0u);
  }
}

// the growth of resident memory from after `warm` episodes to after `total`
long growth_kib(const app::Scenario& sc, const std::string& world, int warm, int total) {
  run_episodes(sc, world, 0, warm);
  const long before = rss_kib();
  run_episodes(sc, world, warm, total);
  const long after = rss_kib();
  std::printf("soak %s: %d episodes; resident %ld KiB after %d, %ld KiB after %d (%+ld KiB)\n",
              world.c_str(), total, before, warm, after, total, after - before);
  return after - before;
}

TEST(Soak, SymbolicEpisodesKeepResidentMemoryFlat) {
  const app::Scenario sc =
      app::load_scenario(PILSIM_SOURCE_DIR "/assets/scenes/table_assembly.json");
  const int n = count_from_env("PILSIM_SOAK_SYMBOLIC", 1000);
  // every episode frees what it allocated: 900 more episodes may not add 4 MiB
  EXPECT_LT(growth_kib(sc, "symbolic", n / 10, n), 4096);
}

TEST(Soak, PhysicalEpisodesKeepResidentMemoryFlat) {
  app::Scenario sc = app::load_scenario(PILSIM_SOURCE_DIR "/assets/scenes/table_assembly.json");
  sc.layout.tables = 1;  // one table: a few seconds per episode
  const int n = count_from_env("PILSIM_SOAK_PHYSICAL", 6);
  if (n < 2) GTEST_SKIP() << "PILSIM_SOAK_PHYSICAL < 2";
  // a Bullet world, Robin and the planner per episode, all freed: the episodes after the
  // first may not add 16 MiB together (one leaked world would; the allocator's own
  // variation between runs was up to about 8 MiB without malloc_trim)
  EXPECT_LT(growth_kib(sc, "physical", 1, n), 16384);
}

}  // namespace
