#include "user/noisy_oracle.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace user {

void validate(const DetectorModel& m) {
  auto in01 = [](double v, const char* field) {
    if (!(v >= 0.0 && v <= 1.0))
      throw std::invalid_argument(std::string(field) + ": expected a number in [0, 1]");
  };
  in01(m.rate, "rate");
  in01(m.wrong_share, "wrong_share");
  if (!(m.threshold > 0.0 && m.threshold < 1.0))
    throw std::invalid_argument("threshold: expected a number in (0, 1)");
  if (!(m.time_min_s >= 0.0 && std::isfinite(m.time_max_s) && m.time_max_s >= m.time_min_s))
    throw std::invalid_argument("time_s: expected [min, max] with 0 <= min <= max");
}

NoisyOracle::NoisyOracle(DetectorModel model, int num_gestures, pil::Rng rng)
    : model_(model), num_gestures_(num_gestures), rng_(rng) {
  validate(model_);
  if (num_gestures_ < 1) throw std::invalid_argument("NoisyOracle: no gestures");
}

task::Detection NoisyOracle::perceive(const task::Sign& shown) {
  task::Detection d;
  d.duration_s = rng_.uniform(model_.time_min_s, model_.time_max_s);
  d.sign = shown;
  if (rng_.bernoulli(model_.rate)) {
    // detected as itself, above the threshold
    d.confidence = rng_.uniform(model_.threshold, 1.0);
    return d;
  }
  const int set_size = shown.kind == task::Sign::Kind::instruction ? num_gestures_ : 2;
  if (set_size > 1 && rng_.bernoulli(model_.wrong_share)) {
    // a wrong gesture of the same set at full confidence; its target is lost
    const int other = static_cast<int>(rng_.below(static_cast<std::uint64_t>(set_size - 1)));
    d.sign.id = other >= shown.id ? other + 1 : other;
    d.sign.target = {};
    d.confidence = 1.0;
    return d;
  }
  // a low-confidence detection: discarded
  d.discarded = true;
  d.confidence = rng_.uniform(0.0, model_.threshold);
  return d;
}

}  // namespace user
