#include "robot/chain.h"

namespace robot {

Chain::Chain(const RobotModel& model, const std::string& base, const std::string& tip) {
  for (int ji : model.path(model.link(base), model.link(tip))) {
    const Joint& j = model.joints()[ji];
    if (j.type == Joint::Type::revolute && j.dof < 0)
      throw ModelError("chain " + base + " -> " + tip + ": mimic joint '" + j.name +
                       "' on the path");
    Step s{j.X_PJ, j.axis, -1};
    if (j.type == Joint::Type::revolute) {
      s.index = static_cast<int>(dofs_.size());
      dofs_.push_back(j.dof);
      limits_.push_back(j.limits);
      names_.push_back(j.name);
    }
    steps_.push_back(s);
  }
}

std::vector<double> Chain::reach_bounds(double tool_m) const {
  std::vector<double> reach(dofs_.size(), 0.0);
  double below = tool_m;  // from the current step's joint origin to the farthest point
  for (auto s = steps_.rbegin(); s != steps_.rend(); ++s) {
    if (s->index >= 0) reach[s->index] = below;
    below += s->X_PJ.translation().norm();
  }
  return reach;
}

Eigen::Isometry3d Chain::forward(const Eigen::VectorXd& q) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (const Step& s : steps_) {
    X = X * s.X_PJ;
    if (s.index >= 0) X.rotate(Eigen::AngleAxisd(q[s.index], s.axis));
  }
  return X;
}

Jacobian Chain::jacobian(const Eigen::VectorXd& q) const {
  // joint axes and origins in the base frame, then the tip
  std::vector<Eigen::Vector3d> w(dofs_.size()), o(dofs_.size());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (const Step& s : steps_) {
    X = X * s.X_PJ;
    if (s.index >= 0) {
      w[s.index] = X.linear() * s.axis;
      o[s.index] = X.translation();
      X.rotate(Eigen::AngleAxisd(q[s.index], s.axis));
    }
  }
  const Eigen::Vector3d p_tip = X.translation();
  Jacobian J(6, size());
  for (int i = 0; i < size(); ++i) {
    J.block<3, 1>(0, i) = w[i].cross(p_tip - o[i]);
    J.block<3, 1>(3, i) = w[i];
  }
  return J;
}

Eigen::VectorXd Chain::gather(const Eigen::VectorXd& q_model) const {
  Eigen::VectorXd q(size());
  for (int i = 0; i < size(); ++i) q[i] = q_model[dofs_[i]];
  return q;
}

void Chain::scatter(const Eigen::VectorXd& q, Eigen::VectorXd& q_model) const {
  for (int i = 0; i < size(); ++i) q_model[dofs_[i]] = q[i];
}

}  // namespace robot
