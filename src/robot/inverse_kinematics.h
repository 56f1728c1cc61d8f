// Inverse kinematics for a hand pose: damped least squares within the usable joint limits,
// with a null-space pull towards a rest posture (a natural elbow), tried from several seeds.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <string>

#include "robot/chain.h"

namespace robot {

struct IkOptions {
  double position_tolerance_m = 1e-4;
  double rotation_tolerance_rad = 1e-3;
  double limit_margin_rad = 10.0 * 3.14159265358979323846 / 180.0;  // usable = hard - margin
  double damping = 0.01;      // lambda of the damped pseudo-inverse
  double max_step_rad = 0.2;  // per joint and iteration
  double null_gain = 0.02;    // pull towards `rest` in the null space of the task
  int max_iterations = 300;
  int restarts = 30;     // extra seeds after the given one and the rest posture
  Eigen::VectorXd rest;  // preferred posture; empty: the middle of the usable range
  // a solution must also pass this test (a collision-free arm, say); the next seed is tried
  // when it does not. Empty: every solution is taken
  std::function<bool(const Eigen::VectorXd&)> accept;
};

struct IkResult {
  bool reached = false;
  Eigen::VectorXd q;  // the best found, within the usable limits
  double position_error_m = 0.0;
  double rotation_error_rad = 0.0;
  int iterations = 0;   // over all seeds
  std::string message;  // why not, when not reached
};

// solves for X_BT = goal (the chain's tip in its base frame), starting from `seed`
IkResult solve_ik(const Chain& chain, const Eigen::Isometry3d& goal, const Eigen::VectorXd& seed,
                  const IkOptions& options = {});

// position and rotation error between two poses (metres, radians)
void pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double& position_m,
                double& rotation_rad);

}  // namespace robot
