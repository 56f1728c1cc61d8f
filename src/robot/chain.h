// A serial chain of Robin's kinematic tree from a base link to a tip link (an arm from its
// base to the grasp frame, the head from the torso to a camera): forward kinematics and the
// geometric Jacobian, over the driven joints on the path.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "robot/robot_model.h"

namespace robot {

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

class Chain {
 public:
  // throws ModelError if base is not above tip, or a mimic joint lies on the path
  Chain(const RobotModel& model, const std::string& base, const std::string& tip);

  int size() const { return static_cast<int>(dofs_.size()); }
  // the model dof of chain joint i
  const std::vector<int>& dofs() const { return dofs_; }
  const JointLimits& limits(int i) const { return limits_.at(i); }
  const std::string& joint_name(int i) const { return names_.at(i); }

  // X_BT: the tip frame in the base frame for chain positions q
  Eigen::Isometry3d forward(const Eigen::VectorXd& q) const;
  // 6 x n geometric Jacobian in the base frame: rows 0-2 the tip's linear velocity, rows 3-5
  // its angular velocity, per unit joint speed
  Jacobian jacobian(const Eigen::VectorXd& q) const;

  // per chain joint, an upper bound on the distance from its axis to any point it moves: the
  // distances between the joint origins down to the tip, plus `tool_m` around the tip (the
  // hand, a held object). A motion dq moves no point more than sum_i reach_i |dq_i|.
  std::vector<double> reach_bounds(double tool_m) const;

  // chain positions taken from / written into a full model position vector
  Eigen::VectorXd gather(const Eigen::VectorXd& q_model) const;
  void scatter(const Eigen::VectorXd& q, Eigen::VectorXd& q_model) const;

 private:
  struct Step {
    Eigen::Isometry3d X_PJ;
    Eigen::Vector3d axis;
    int index;  // chain joint index, or -1 for a fixed joint
  };
  std::vector<Step> steps_;
  std::vector<int> dofs_;
  std::vector<JointLimits> limits_;
  std::vector<std::string> names_;
};

}  // namespace robot
