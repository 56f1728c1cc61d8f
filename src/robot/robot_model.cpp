#include "robot/robot_model.h"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

namespace robot {

JointLimits::JointLimits(double lo, double hi, double vel) : lower(lo), upper(hi), velocity(vel) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
    throw ModelError("joint limits: expected lower < upper");
  if (!(vel > 0.0 && std::isfinite(vel))) throw ModelError("joint limits: expected velocity > 0");
}

namespace {

Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

}  // namespace

RobotModel RobotModel::load(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ModelError(file + ": cannot open the URDF");
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr m = urdf::parseURDF(text.str());
  if (!m) throw ModelError(file + ": not a valid URDF (urdfdom could not parse it)");

  RobotModel r;
  r.name_ = m->getName();
  // links in name order, so indices do not depend on the XML order
  std::map<std::string, int> link_index;
  for (const auto& [name, l] : m->links_) {
    link_index[name] = static_cast<int>(r.links_.size());
    r.links_.push_back(name);
  }
  r.parent_joint_.assign(r.links_.size(), -1);
  r.geometry_.resize(r.links_.size());
  for (const auto& [name, l] : m->links_) {
    LinkGeometry& g = r.geometry_[link_index[name]];
    if (l->inertial) {
      const urdf::Inertial& li = *l->inertial;
      g.mass = li.mass;
      g.X_LI = to_eigen(li.origin);
      g.inertia << li.ixx, li.ixy, li.ixz, li.ixy, li.iyy, li.iyz, li.ixz, li.iyz, li.izz;
      if (!(li.mass >= 0.0) || !std::isfinite(g.inertia.sum()) ||
          g.inertia.diagonal().minCoeff() < 0.0)
        throw ModelError(file + ": link " + name + ": <inertial> needs a mass >= 0 and a " +
                         "non-negative inertia diagonal");
    }
    if (!l->collision || !l->collision->geometry) continue;
    if (l->collision->geometry->type != urdf::Geometry::MESH)
      throw ModelError(file + ": link " + name + ": only mesh collision geometry is supported");
    const auto* mesh = static_cast<const urdf::Mesh*>(l->collision->geometry.get());
    g.mesh = mesh->filename;
    g.scale = Eigen::Vector3d(mesh->scale.x, mesh->scale.y, mesh->scale.z);
    g.X_LG = to_eigen(l->collision->origin);
  }
  r.root_ = link_index.at(m->getRoot()->name);

  std::map<std::string, int> joint_index;
  for (const auto& [name, uj] : m->joints_) {
    Joint j;
    j.name = name;
    j.parent_link = link_index.at(uj->parent_link_name);
    j.child_link = link_index.at(uj->child_link_name);
    j.X_PJ = to_eigen(uj->parent_to_joint_origin_transform);
    if (uj->type == urdf::Joint::REVOLUTE) {
      j.type = Joint::Type::revolute;
      j.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
      if (j.axis.norm() < 1e-9) throw ModelError(file + ": joint " + name + ": zero axis");
      j.axis.normalize();
      if (!uj->limits) throw ModelError(file + ": joint " + name + ": no <limit>");
      try {
        j.limits = JointLimits(uj->limits->lower, uj->limits->upper, uj->limits->velocity);
        j.effort = uj->limits->effort;
        if (!(j.effort >= 0.0)) throw ModelError("effort must be >= 0");
      } catch (const ModelError& e) {
        throw ModelError(file + ": joint " + name + ": " + e.what());
      }
    } else if (uj->type != urdf::Joint::FIXED) {
      throw ModelError(file + ": joint " + name + ": only fixed and revolute joints are supported");
    }
    joint_index[name] = static_cast<int>(r.joints_.size());
    r.parent_joint_[j.child_link] = static_cast<int>(r.joints_.size());
    r.joints_.push_back(j);
  }

  // dofs: revolute joints that do not mimic another, in name order
  for (size_t i = 0; i < r.joints_.size(); ++i) {
    const auto& uj = m->joints_.at(r.joints_[i].name);
    if (r.joints_[i].type == Joint::Type::revolute && !uj->mimic) {
      r.joints_[i].dof = static_cast<int>(r.dof_joint_.size());
      r.dof_joint_.push_back(static_cast<int>(i));
    }
  }
  for (auto& j : r.joints_) {
    const auto& uj = m->joints_.at(j.name);
    if (!uj->mimic) continue;
    const auto it = joint_index.find(uj->mimic->joint_name);
    if (it == joint_index.end() || r.joints_[it->second].dof < 0)
      throw ModelError(file + ": joint " + j.name + ": mimics '" + uj->mimic->joint_name +
                       "', which is not a driven revolute joint");
    j.mimic_dof = r.joints_[it->second].dof;
    j.mimic_multiplier = uj->mimic->multiplier;
    j.mimic_offset = uj->mimic->offset;
  }

  // a parents-first order of the joints
  std::function<void(int)> visit = [&](int link) {
    for (size_t i = 0; i < r.joints_.size(); ++i)
      if (r.joints_[i].parent_link == link) {
        r.order_.push_back(static_cast<int>(i));
        visit(r.joints_[i].child_link);
      }
  };
  visit(r.root_);
  if (r.order_.size() != r.joints_.size())
    throw ModelError(file + ": the joints do not form a tree");
  return r;
}

int RobotModel::link(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i)
    if (links_[i] == name) return static_cast<int>(i);
  throw ModelError("robot " + name_ + ": no link named '" + name + "'");
}

int RobotModel::joint(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  throw ModelError("robot " + name_ + ": no joint named '" + name + "'");
}

int RobotModel::dof_of(const std::string& joint_name) const {
  const int d = joints_[joint(joint_name)].dof;
  if (d < 0) throw ModelError("robot " + name_ + ": joint '" + joint_name + "' is not driven");
  return d;
}

double RobotModel::joint_position(const Joint& j, const Eigen::VectorXd& q) const {
  if (j.dof >= 0) return q[j.dof];
  if (j.mimic_dof >= 0) return j.mimic_multiplier * q[j.mimic_dof] + j.mimic_offset;
  return 0.0;
}

std::vector<Eigen::Isometry3d> RobotModel::link_poses(const Eigen::VectorXd& q) const {
  if (q.size() != num_dofs()) throw ModelError("link_poses: expected one position per dof");
  std::vector<Eigen::Isometry3d> X_WL(links_.size(), Eigen::Isometry3d::Identity());
  for (int ji : order_) {
    const Joint& j = joints_[ji];
    Eigen::Isometry3d X_PC = j.X_PJ;
    if (j.type == Joint::Type::revolute)
      X_PC.rotate(Eigen::AngleAxisd(joint_position(j, q), j.axis));
    X_WL[j.child_link] = X_WL[j.parent_link] * X_PC;
  }
  return X_WL;
}

std::vector<int> RobotModel::path(int base, int tip) const {
  std::vector<int> up;
  for (int l = tip; l != base; l = joints_[parent_joint_[l]].parent_link) {
    if (parent_joint_[l] < 0)
      throw ModelError("robot " + name_ + ": link '" + links_[base] + "' is not above '" +
                       links_[tip] + "'");
    up.push_back(parent_joint_[l]);
  }
  return {up.rbegin(), up.rend()};
}

}  // namespace robot
