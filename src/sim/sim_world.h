// The Bullet world of the table-assembly scene: Robin as one btMultiBody with a joint motor
// per driven joint (fixed base: the torso), the table, the leg racks, the legs as rigid
// bodies, the user's table top and the user's hand as a kinematic body. It knows nothing of
// PIL or the task: it moves bodies, holds grasps and answers collision and contact queries.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "robot/robot_model.h"
#include "sim/mesh_library.h"
#include "sim/scene.h"

class btMultiBodyDynamicsWorld;
class btMultiBody;
class btRigidBody;
class btCollisionObject;
class btCollisionShape;
class btMultiBodyJointMotor;
class btMultiBodyFixedConstraint;
class btTypedConstraint;

namespace sim {

// where a body is: for snapshots and the renderer
struct BodyPose {
  std::string name;
  std::string mesh;  // the mesh it is drawn with ("" for primitives)
  Eigen::Isometry3d X_WB;
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  // drawn in this colour instead of the mesh's materials (e.g. a user's skin tone)
  std::optional<Eigen::Vector3d> colour;
  // the colour of the mesh's parts of the material "skin" (the mannequin's face: the user's)
  std::optional<Eigen::Vector3d> skin;
};

class SimWorld {
 public:
  // builds the scene; throws MeshError or robot::ModelError naming what is missing
  SimWorld(const robot::RobotModel& model, const SceneSpec& scene, const std::string& asset_root);
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  const SceneSpec& scene() const { return scene_; }
  const robot::RobotModel& model() const { return model_; }
  double dt() const { return 1.0 / scene_.physics.rate_hz; }
  double time() const { return static_cast<double>(steps_) * dt(); }
  long steps() const { return steps_; }

  // one physics step; contacts of the robot with the table and the user are counted
  void step();

  // the most torque the motor of model dof `dof` applies (N m; its URDF effort), 0 if none
  double motor_max_torque(int dof) const;
  // the torque each model dof's motor applied in the last step (N m, about the joint's axis;
  // a branch that sleeps applies none); what a joint torque sensor of the LWR 4+ reads
  Eigen::VectorXd motor_torques() const;
  // joint motors: targets for every model dof (positions, velocities)
  void set_targets(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  const Eigen::VectorXd& targets() const { return target_q_; }
  // puts every joint at q at once, at rest, with the motors' targets there (the start pose)
  void reset_joints(const Eigen::VectorXd& q);
  // the measured joint positions of every model dof
  Eigen::VectorXd joint_positions() const;
  // X_WL of a model link, from Bullet's state
  Eigen::Isometry3d link_pose(int model_link) const;

  // legs
  int num_legs() const { return static_cast<int>(legs_.size()); }
  Eigen::Isometry3d leg_pose(int i) const;
  // fixes the leg rigidly to a robot link at their current relative pose
  void attach_to_robot(int leg, int model_link);
  // lets it go
  void detach_from_robot();
  int held_leg() const { return held_leg_; }
  // the leg's pose in the holding link's frame, while held
  Eigen::Isometry3d held_offset() const { return X_LLeg_; }
  // steps in which the held leg slid in the grip (more than grasp_hold_n pulled at it)
  int grip_slips() const { return grip_slips_; }
  // true when the leg touches the robot link (a contact point this step)
  bool touches(int leg, int model_link) const;
  // the user's assembly: fixes the leg standing in a table-top socket (static from now on)
  void insert_in_socket(int leg, const Eigen::Isometry3d& X_W_socket);
  // puts the leg somewhere (a recovery, a test's push), dynamic
  void place_leg(int leg, const Eigen::Isometry3d& X_WLeg);
  // the leg's linear velocity
  Eigen::Vector3d leg_velocity(int i) const;
  // applies an impulse at the leg's centre (tests knock legs off)
  void push_leg(int leg, const Eigen::Vector3d& impulse);

  // the user's hand (kinematic), its frame at the palm's centre (z: out of the palm, x: along
  // the fingers); the palm's surface is kPalmHalfThickness above the frame
  void set_user_hand(const Eigen::Isometry3d& X_WH);
  Eigen::Isometry3d user_hand() const;
  // the user's grip (from contact, up to physics.user_grip_n): carries the leg with the hand
  // at their present relative pose; -1 lets go
  void carry_with_user_hand(int leg);
  int carried_leg() const { return carried_leg_; }
  // times a leg was pulled out of the user's grip (it fell)
  int user_drops() const { return user_drops_; }
  // true when the leg touches the user's hand (a contact point this step)
  bool leg_touches_user_hand(int leg) const;
  // how the user's hand is drawn: these bodies (world poses, e.g. sim::hand_bodies() of a
  // posed gesture) in snapshot() instead of the single "user_hand" palm; nullopt: the palm
  // again. Drawing only: the kinematic hand's physics and pose (user_hand()) stay as they are.
  void set_user_hand_shape(std::optional<std::vector<BodyPose>> bodies);
  const std::optional<std::vector<BodyPose>>& user_hand_shape() const { return user_hand_shape_; }
  // the user's skin tone (RGB in [0, 1]), which their face is drawn in (nullopt: the mesh's)
  void set_user_skin(std::optional<Eigen::Vector3d> rgb) { user_skin_ = rgb; }

  // the first thing the robot at configuration q would hit (the acting arm's and hand's
  // links and the held leg against the table, racks, legs, the table top, obstacles, the
  // user's body and Robin's own torso, neck, head and right arm, a link's tree neighbour
  // excepted), or nothing; legs in `ignore` are left out (the one about to be grasped). The
  // user's hand is not among them: it moves, and the robot keeps its margin from the hand
  // where it saw it last (physical::UserClearance), not where the simulation has it
  std::optional<std::string> collision_at(const Eigen::VectorXd& q,
                                          const std::vector<int>& ignore = {}) const;

  // unplanned contacts seen so far (steps with a contact)
  int contacts_robot_table() const { return contacts_table_; }
  int contacts_robot_user() const { return contacts_user_; }
  // steps in which the acting arm touched Robin's torso, neck, head or right arm
  int contacts_robot_self() const { return contacts_self_; }

  // every body's pose: the robot's links, legs, table, racks, table top, user's hand
  std::vector<BodyPose> snapshot() const;
  // one JSON line: time, joint positions, body poses (fixed precision, byte-stable)
  std::string snapshot_json(const std::string& event) const;

 private:
  struct Static {
    std::string name, mesh;
    btCollisionShape* shape;
    btRigidBody* body;
    Eigen::Vector3d scale;
  };
  void build_robot(MeshLibrary& meshes);
  void build_scene(MeshLibrary& meshes);
  btRigidBody* add_static(const std::string& name, const std::string& mesh, btCollisionShape* shape,
                          const Eigen::Isometry3d& X, const Eigen::Vector3d& scale);
  void count_contacts();
  void regrip_if_slipped();
  void check_user_grip();
  // the acting arm's links (left_lwr_base and below: the left arm and hand)
  bool acting_link(int model_link) const;
  void find_allowed_self_contacts();

  const robot::RobotModel& model_;
  SceneSpec scene_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  // Robin in Bullet: a fixed-base multibody per branch of the torso (robot_parts.cpp); where
  // each model link is: its branch, its Bullet link (-1 the base, -2 none) and its frame in
  // that link's frame (Bullet's link frames sit at the centres of mass; a massless leaf
  // frame has no link of its own and is its parent's times the fixed joint)
  struct LinkRef {
    int part = 0, link = -2;
    Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  };
  struct Motor {
    btMultiBodyJointMotor* motor = nullptr;
    int part = 0, link = 0;
    int dof = -1;         // the model dof it follows
    bool own_dof = true;  // false: a mimic joint
    double mult = 1.0, off = 0.0;
  };
  void update_robot_transforms(bool colliders);
  int collides_with(int model_link) const;  // the collision mask of a link's collider
  void wake_part(int part);
  std::vector<btMultiBody*> parts_;
  std::vector<LinkRef> link_ref_;  // per model link
  std::vector<Motor> motors_;      // per revolute joint
  Eigen::VectorXd target_q_, target_qd_;
  std::vector<btRigidBody*> legs_;
  std::vector<bool> leg_fixed_;
  std::vector<Static> statics_;
  std::vector<btCollisionObject*> link_colliders_;  // per model link, or null
  std::vector<const btCollisionObject*> self_obstacles_;  // robot links not of the acting arm
  // per model link of the acting arm: the robot links it may touch (find_allowed_self_contacts)
  std::vector<std::vector<const btCollisionObject*>> self_allowed_;
  btCollisionShape* leg_shape_ = nullptr;
  btRigidBody* user_hand_ = nullptr;
  btMultiBodyFixedConstraint* grasp_ = nullptr;
  btTypedConstraint* carry_ = nullptr;
  int held_leg_ = -1, held_link_ = -1, carried_leg_ = -1;
  std::optional<std::vector<BodyPose>> user_hand_shape_;
  std::optional<Eigen::Vector3d> user_skin_;
  Eigen::Isometry3d X_LLeg_ = Eigen::Isometry3d::Identity();
  long steps_ = 0;
  int contacts_table_ = 0, contacts_user_ = 0, contacts_self_ = 0;
  int grip_slips_ = 0;
  int user_drops_ = 0;
};

// the user's palm: half its thickness (hand_palm.glb: 25 mm thick), and the mesh's frame (at
// the wrist, fingers along +x, 90 mm to the knuckles) in the hand's frame (the palm's centre)
constexpr double kPalmHalfThickness = 0.0125;
inline Eigen::Isometry3d palm_mesh_in_hand() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(-0.045, 0, 0);
  return X;
}

}  // namespace sim
