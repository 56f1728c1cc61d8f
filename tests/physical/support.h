// What the physical world's tests share: Robin's model, loaded once, and the paper's task
// vocabulary with its actions by name.
#pragma once

#include <string>

#include "robot/robot_model.h"
#include "task/task_vocabulary.h"

namespace physical_test {

inline const robot::RobotModel& robin() {
  static const robot::RobotModel m =
      robot::RobotModel::load(std::string(PILSIM_SOURCE_DIR) + "/assets/robots/robin.urdf");
  return m;
}

inline const task::TaskVocabulary& paper_vocabulary() {
  static const task::TaskVocabulary v = task::TaskVocabulary::paper();
  return v;
}

// an action of the paper's vocabulary by name
inline int A(const char* name) { return paper_vocabulary().vocab().find_action(name); }

}  // namespace physical_test
