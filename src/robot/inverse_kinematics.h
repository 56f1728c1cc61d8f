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
  // lambda of the damped pseudo-inverse: `damping` away from singularities, growing to
  // `max_damping` as the smallest singular value of the Jacobian falls below
  // `singular_threshold` (damping that grows near singularities, so a nearly stretched or
  // wrist-aligned arm takes small, smooth steps instead of huge ones)
  double damping = 0.01;
  double max_damping = 0.1;
  double singular_threshold = 0.05;
  double max_step_rad = 0.2;  // per joint and iteration
  double null_gain = 0.02;    // pull towards `rest` in the null space of the task
  int max_iterations = 300;
  int restarts = 30;     // extra seeds after the given one and the rest posture
  // preferred posture, pulled towards in the task's null space; empty: the middle of the
  // usable range (for the LWR 4+ that is the straight, doubly singular arm: callers that move
  // an arm give a bent-elbow posture, robot::bent_elbow_rest)
  Eigen::VectorXd rest;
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

// the damping lambda for a Jacobian whose smallest singular value is sigma_min (see IkOptions)
double ik_damping(double sigma_min, const IkOptions& options);

// a 7-dof arm's bent-elbow rest posture: the usable range's middle with the elbow (chain
// joint 3, the LWR's A4) bent by `elbow_rad` and the wrist's A6 by `wrist_rad` the same way,
// clamped to the usable limits; the arm is then far from both of its singularities (the
// stretched elbow, A4 = 0, and the aligned wrist, A6 = 0)
Eigen::VectorXd bent_elbow_rest(const Chain& chain, double elbow_rad = 1.4, double wrist_rad = 0.6,
                                double margin_rad = 10.0 * 3.14159265358979323846 / 180.0);

// position and rotation error between two poses (metres, radians)
void pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double& position_m,
                double& rotation_rad);

}  // namespace robot
