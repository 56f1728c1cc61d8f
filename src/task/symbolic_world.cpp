#include "task/symbolic_world.h"

namespace task {

SymbolicWorld::SymbolicWorld(TableAssembly task, TimingModel timing)
    : task_(std::move(task)), timing_(timing) {}

ActionOutcome SymbolicWorld::execute(int action) {
  ActionOutcome out;
  const ActionEffect& e = task_.vocabulary().effect(action);
  // NT: planning and moving the arm, then the hand
  if (e.move != Move::none) out.duration_s += timing_.plan_s + timing_.arm_s;
  if (e.hand != HandOp::none) out.duration_s += timing_.hand_s;
  out.effect = task_.apply(action);
  return out;
}

}  // namespace task
