// Collision-free paths in an arm's joint space with OMPL: the straight path when it is free,
// else RRTConnect (or another planner by name) within a time budget, then simplified. The
// validity of a configuration comes from the caller (the Bullet world's collision queries),
// so this layer knows no simulator.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "robot/robot_model.h"

namespace plan {

struct PlannerOptions {
  std::string planner = "rrt_connect";  // rrt_connect, rrt, prm, kpiece
  double time_budget_s = 1.0;           // per query
  double resolution_rad = 0.02;         // motions are checked at this joint spacing
  bool simplify = true;
};

// true when the whole arm is free at q (chain positions)
using Validity = std::function<bool(const Eigen::VectorXd& q)>;

struct PlanResult {
  bool solved = false;
  bool straight = false;                // the straight path was free: no search needed
  std::vector<Eigen::VectorXd> path;    // start ... goal, when solved
  double planning_s = 0.0;              // wall-clock time of the query
  std::string message;                  // why not, when not solved
};

class ArmPlanner {
 public:
  // `limits`: the usable range of each joint; throws std::invalid_argument for an unknown
  // planner name
  ArmPlanner(std::vector<robot::JointLimits> limits, Validity valid, PlannerOptions options);

  PlanResult plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal) const;
  // every configuration along the path, at `resolution_rad`, is valid
  bool path_valid(const std::vector<Eigen::VectorXd>& path, double resolution_rad) const;

  static bool known_planner(const std::string& name);

 private:
  std::vector<robot::JointLimits> limits_;
  Validity valid_;
  PlannerOptions options_;
};

}  // namespace plan
