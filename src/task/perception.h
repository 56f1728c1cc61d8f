// The perception seam (architecture.md): what the robot detects when the user shows a
// gesture. NoisyOracle (user/) draws from a detection rate; CameraPerception (later) renders
// the head camera and runs the detector. The loop sees only this interface.
#pragma once

#include "task/table_assembly.h"

namespace task {

// a gesture the user shows: an instruction gesture of G (with its pointing target, if any)
// or a feedback gesture of F
struct Sign {
  enum class Kind { instruction, feedback };
  Kind kind = Kind::instruction;
  int id = 0;  // index into G, or 0 = ok (thumb up), 1 = not ok (thumb down)
  Target target;
  bool operator==(const Sign&) const = default;
};

struct Detection {
  bool discarded = false;   // confidence below the threshold: the user has to repeat
  Sign sign;                // what was detected (meaningless when discarded)
  double confidence = 0.0;  // in [0, 1]
  double duration_s = 0.0;  // interaction-effort time the detection took
};

class Perception {
 public:
  virtual ~Perception() = default;
  // detects the shown sign; an implementation draws its randomness from its own seeded stream
  virtual Detection perceive(const Sign& shown) = 0;
};

}  // namespace task
