#include "app/factory.h"

#include "pil/chooser.h"
#include "pil/policy.h"
#include "pil/rng.h"
#include "task/symbolic_world.h"
#include "user/noisy_oracle.h"
#include "user/virtual_user.h"

namespace app {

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

EpisodeRun run_episode(const Scenario& sc, const EpisodeSpec& spec) {
  if (spec.world != "symbolic")
    throw InputError("world '" + spec.world +
                     "' is not available yet (the Bullet world is a later issue); "
                     "use --world symbolic");
  if (spec.perception != "oracle")
    throw InputError("perception '" + spec.perception +
                     "' is not available yet (the camera perception is a later issue); "
                     "use --perception oracle");

  // every random choice of the episode comes from its seed, one stream per part
  task::SymbolicWorld world(task::TableAssembly(sc.vocab, sc.layout), sc.timing);
  user::DetectorModel det = sc.detector;
  det.rate = spec.detection_rate;
  user::NoisyOracle perception(det, sc.vocab.vocab().num_gestures(),
                               pil::Rng::derive(spec.seed, "detector"));
  user::VirtualUser person(sc.vocab, sc.user, pil::Rng::derive(spec.seed, "user"));
  pil::RngChooser chooser(pil::Rng::derive(spec.seed, "policy"));
  auto policy = pil::make_policy(spec.method, sc.vocab.vocab(), chooser, sc.user.meanings);
  if (spec.start) {
    try {
      policy->load(*spec.start);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("learnt associations: ") + e.what());
    }
  }

  loop::Episode episode(sc.vocab, world, perception, person, *policy, sc.protocol);
  EpisodeRun run;
  run.result = episode.run();
  run.learnt = policy->knowledge();
  return run;
}

}  // namespace app
