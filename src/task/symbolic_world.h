// The symbolic world: every action takes effect at once; its duration comes from a timing
// model (section 4.2's NT without a robot).
#pragma once

#include "task/world.h"

namespace task {

struct TimingModel {
  double gaze_s = 0.6;  // one head motion
  double hand_s = 1.2;  // opening or closing the SDH-2
  double arm_s = 3.5;   // one arm motion
  double plan_s = 0.4;  // planning one arm motion
};

class SymbolicWorld final : public World {
 public:
  SymbolicWorld(TableAssembly task, TimingModel timing);

  const TableAssembly& task() const override { return task_; }
  void point_at(const Target& target) override { task_.point_at(target); }
  ActionOutcome execute(int action) override;
  double gaze(int) override { return timing_.gaze_s; }

 private:
  TableAssembly task_;
  TimingModel timing_;
};

}  // namespace task
