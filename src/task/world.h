// The world seam (architecture.md): where PIL actions and gazes are carried out. The
// symbolic world does it at once with a timing model; the physical world (later) plans and
// moves in Bullet. The loop sees only this interface.
#pragma once

#include <string>

#include "task/table_assembly.h"

namespace task {

struct ActionOutcome {
  double duration_s = 0.0;  // neglect-tolerance time the action took (planning + motion)
  Effect effect;            // what it did to the task
  bool failed = false;      // the world could not carry it out (then nothing changed)
  std::string message;      // why, when failed
  double wall_s = 0.0;      // of duration_s, the wall-clock part (the physical world's
                            // planning): NT, but not simulated time (loop/timeline.h)
};

class World {
 public:
  virtual ~World() = default;

  // the task as the world has it now; valid until the next call that changes the world
  virtual const TableAssembly& task() const = 0;
  // a pointing gesture indicated this target (a leg or a location)
  virtual void point_at(const Target& target) = 0;
  // carries out action a (an index of the task vocabulary); must not throw for a feasible
  // or infeasible action: a world fault comes back as failed with a message
  virtual ActionOutcome execute(int action) = 0;
  // moves the head to gaze e (an index of the vocabulary's gazes); returns the seconds it took
  virtual double gaze(int e) = 0;
};

}  // namespace task
