// Robin's kinematic tree, read from URDF with urdfdom (assets/robots/robin.urdf). Poses
// carry their frames in their names: X_PC is the pose of frame C in frame P, W the world.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace robot {

// bad model input (a missing file, a malformed URDF, an unknown link): the message names it
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// a joint's range and speed; validated: lower < upper, velocity > 0
struct JointLimits {
  double lower = 0.0, upper = 0.0;  // rad
  double velocity = 0.0;            // rad/s
  JointLimits() = default;
  JointLimits(double lo, double hi, double vel);
  bool contains(double q) const { return q >= lower && q <= upper; }
  double clamp(double q) const { return q < lower ? lower : (q > upper ? upper : q); }
};

struct Joint {
  enum class Type { fixed, revolute };
  std::string name;
  Type type = Type::fixed;
  int parent_link = -1, child_link = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // joint frame in the parent link
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         // unit, in the joint frame
  JointLimits limits;                                      // hard limits (revolute only)
  double effort = 0.0;  // N m, the URDF's <limit effort> (revolute only; 0: unlimited)
  int dof = -1;        // index into the position vector, or -1 (fixed or mimic)
  int mimic_dof = -1;  // a mimic joint follows this dof ...
  double mimic_multiplier = 1.0, mimic_offset = 0.0;  // ... as q = m * q_dof + offset
};

// a link's collision geometry: a mesh file (as the URDF names it) placed in the link frame
struct LinkGeometry {
  std::string mesh;                                        // e.g. package://pilsim/assets/...
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  // the mesh frame in the link frame
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  double mass = 0.0;  // kg, from <inertial> (0: none)
  // the URDF's <inertial>: the centre of mass frame in the link frame and the inertia
  // tensor about the centre of mass, in that frame (kg m^2)
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

// a mass the robot carries (a held object), at point p_L of link `link`; mass 0: none
struct PointLoad {
  int link = -1;
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();
  double mass = 0.0;
};

class RobotModel {
 public:
  // reads and checks a URDF; throws ModelError naming the file and what is wrong
  static RobotModel load(const std::string& urdf_file);

  const std::string& name() const { return name_; }
  int num_links() const { return static_cast<int>(links_.size()); }
  int num_dofs() const { return static_cast<int>(dof_joint_.size()); }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::string& link_name(int i) const { return links_.at(i); }
  // the joint that moves dof i
  const Joint& dof(int i) const { return joints_.at(dof_joint_.at(i)); }

  // index by name; throws ModelError for an unknown name
  int link(const std::string& name) const;
  int joint(const std::string& name) const;
  int dof_of(const std::string& joint_name) const;

  // every dof at zero
  Eigen::VectorXd zero() const { return Eigen::VectorXd::Zero(num_dofs()); }
  // X_WL of every link for positions q (size num_dofs()); the root is at the world origin
  std::vector<Eigen::Isometry3d> link_poses(const Eigen::VectorXd& q) const;
  // inverse dynamics (dynamics.cpp): the torque each dof's joint must apply (N m, about its
  // axis) for the robot at q, qd to accelerate at qdd under gravity g, with the URDF's
  // masses, centres of mass and inertias and a load it carries; a mimic joint's torque
  // counts for its dof times its multiplier
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd, const Eigen::Vector3d& g,
                                   const PointLoad& load = {}) const;
  // what holds the robot still at q
  Eigen::VectorXd gravity_torques(const Eigen::VectorXd& q, const Eigen::Vector3d& g,
                                  const PointLoad& load = {}) const {
    return inverse_dynamics(q, zero(), zero(), g, load);
  }
  // the position of joint j given q (mimic joints follow their dof)
  double joint_position(const Joint& j, const Eigen::VectorXd& q) const;
  // the joints on the path from link `base` down to link `tip` (base must be an ancestor)
  std::vector<int> path(int base, int tip) const;
  // the root link
  int root() const { return root_; }
  // the parent link of a link (-1 for the root)
  int parent(int link) const {
    const int j = parent_joint_.at(link);
    return j < 0 ? -1 : joints_[j].parent_link;
  }
  // the joints, parents before children
  const std::vector<int>& joint_order() const { return order_; }
  // a link's collision geometry and mass (mesh empty when it has none)
  const LinkGeometry& geometry(int link) const { return geometry_.at(link); }

 private:
  std::string name_;
  std::vector<std::string> links_;
  std::vector<Joint> joints_;
  std::vector<int> parent_joint_;  // per link, -1 for the root
  std::vector<int> dof_joint_;
  std::vector<int> order_;  // joints, parents before children
  std::vector<LinkGeometry> geometry_;
  int root_ = -1;
};

}  // namespace robot
