// NoisyOracle: the detector model of section 4.1. Each shown gesture is detected correctly
// with the detection rate d; a miss is either a wrong gesture of the same set at full
// confidence, or a low-confidence detection that is discarded (the user repeats). Applied
// to instruction and feedback gestures alike.
#pragma once

#include "pil/rng.h"
#include "task/perception.h"

namespace user {

struct DetectorModel {
  double rate = 1.0;         // d: chance a shown gesture is detected as itself
  double wrong_share = 0.5;  // share of misses that are a wrong gesture (else discarded)
  double threshold = 0.5;    // confidence below which a detection is discarded
  double time_min_s = 1.5;   // detection time per gesture, drawn uniformly (section 4.2)
  double time_max_s = 2.5;
};

class NoisyOracle final : public task::Perception {
 public:
  // validates the model; throws std::invalid_argument naming the field
  NoisyOracle(DetectorModel model, int num_gestures, pil::Rng rng);
  task::Detection perceive(const task::Sign& shown) override;

 private:
  DetectorModel model_;
  int num_gestures_;
  pil::Rng rng_;
};

// throws std::invalid_argument with the field name when a value is out of range
void validate(const DetectorModel& m);

}  // namespace user
