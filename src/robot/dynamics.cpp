// RobotModel's inverse dynamics: the recursive Newton-Euler algorithm over the URDF's tree,
// in world coordinates (issue 18: the joint torques a motion needs, against which the
// physical layer reads external torques from the motors, as the LWR 4+ does from its joint
// torque sensors).
#include "robot/robot_model.h"

namespace robot {

Eigen::VectorXd RobotModel::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                             const Eigen::VectorXd& qdd,
                                             const Eigen::Vector3d& g,
                                             const PointLoad& load) const {
  if (qd.size() != num_dofs() || qdd.size() != num_dofs())
    throw ModelError("inverse_dynamics: expected one velocity and acceleration per dof");
  const std::vector<Eigen::Isometry3d> X_WL = link_poses(q);
  const int n = num_links();
  // per link: angular velocity and acceleration, the linear acceleration of its origin; the
  // root stands still, accelerating upwards at g (so that every link feels its weight)
  std::vector<Eigen::Vector3d> w(n, Eigen::Vector3d::Zero()), dw(n, Eigen::Vector3d::Zero()),
      a(n, Eigen::Vector3d::Zero());
  a[root_] = -g;
  auto rate = [&](const Joint& j, const Eigen::VectorXd& v) {
    if (j.type != Joint::Type::revolute) return 0.0;
    if (j.dof >= 0) return v[j.dof];
    return j.mimic_dof >= 0 ? j.mimic_multiplier * v[j.mimic_dof] : 0.0;
  };
  for (int ji : order_) {
    const Joint& j = joints_[ji];
    const int p = j.parent_link, c = j.child_link;
    const Eigen::Vector3d axis = X_WL[c].linear() * j.axis;
    const Eigen::Vector3d r = X_WL[c].translation() - X_WL[p].translation();
    const Eigen::Vector3d spin = axis * rate(j, qd);
    w[c] = w[p] + spin;
    dw[c] = dw[p] + axis * rate(j, qdd) + w[p].cross(spin);
    a[c] = a[p] + dw[p].cross(r) + w[p].cross(w[p].cross(r));
  }
  // per link: the force and the moment about its origin that it and all below it need
  std::vector<Eigen::Vector3d> F(n, Eigen::Vector3d::Zero()), N(n, Eigen::Vector3d::Zero());
  auto point_mass = [&](int l, const Eigen::Vector3d& r, double m) {
    // a mass at r from link l's origin (world coordinates)
    const Eigen::Vector3d f = m * (a[l] + dw[l].cross(r) + w[l].cross(w[l].cross(r)));
    F[l] += f;
    N[l] += r.cross(f);
  };
  for (int l = 0; l < n; ++l) {
    const LinkGeometry& m = geometry_[l];
    if (m.mass <= 0.0) continue;
    const Eigen::Matrix3d R = X_WL[l].linear() * m.X_LI.linear();
    const Eigen::Vector3d r = X_WL[l].linear() * m.X_LI.translation();
    point_mass(l, r, m.mass);
    const Eigen::Matrix3d I = R * m.inertia * R.transpose();
    N[l] += I * dw[l] + w[l].cross(I * w[l]);
  }
  if (load.mass > 0.0) point_mass(load.link, X_WL.at(load.link).linear() * load.p_L, load.mass);
  // children before parents: each joint carries what is below it
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(num_dofs());
  for (auto it = order_.rbegin(); it != order_.rend(); ++it) {
    const Joint& j = joints_[*it];
    const int p = j.parent_link, c = j.child_link;
    if (j.type == Joint::Type::revolute) {
      const int d = j.dof >= 0 ? j.dof : j.mimic_dof;
      if (d >= 0)
        tau[d] += (j.dof >= 0 ? 1.0 : j.mimic_multiplier) * (X_WL[c].linear() * j.axis).dot(N[c]);
    }
    const Eigen::Vector3d r = X_WL[c].translation() - X_WL[p].translation();
    F[p] += F[c];
    N[p] += N[c] + r.cross(F[c]);
  }
  return tau;
}

}  // namespace robot
