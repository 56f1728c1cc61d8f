// Collision-free paths in an arm's joint space with OMPL: the straight path when it is free,
// else RRTConnect (or another planner by name) for a number of iterations, then simplified,
// every random draw from the query's seed so that a query replays in any process. The
// validity of a configuration comes from the caller (the Bullet world's collision queries),
// so this layer knows no simulator.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "robot/robot_model.h"

namespace plan {

struct PlannerOptions {
  std::string planner = "rrt_connect";  // rrt_connect, rrt, kpiece
  // a search ends after this many planner iterations (so that it replays on any machine);
  // the time budget is only a safety net, and a search it ends is reported
  int max_iterations = 20000;
  double time_budget_s = 1.0;
  // how densely a motion is checked: with `reach_m` (per joint, an upper bound on the distance
  // from its axis to any point of what it moves), so that no point moves more than
  // `check_step_m` between two checks; without it, every `resolution_rad` of the largest
  // joint change. The straight path, OMPL's motion validator and path_valid() all use it.
  std::vector<double> reach_m;
  double check_step_m = 0.005;
  double resolution_rad = 0.02;
  // the query's random stream: the same seed, start, goal and world give the same path
  std::uint64_t seed = 1;
  bool simplify = true;
};

// true when the whole arm is free at q (chain positions)
using Validity = std::function<bool(const Eigen::VectorXd& q)>;

struct PlanResult {
  bool solved = false;
  bool straight = false;                // the straight path was free: no search needed
  std::vector<Eigen::VectorXd> path;    // start ... goal, when solved
  double planning_s = 0.0;              // wall-clock time of the query
  int iterations = 0;                   // planner iterations the search took
  bool time_capped = false;             // the safety net's time budget ended the search
  std::string message;                  // why not, when not solved
};

class ArmPlanner {
 public:
  // `limits`: the usable range of each joint; throws std::invalid_argument for an unknown
  // planner name
  ArmPlanner(std::vector<robot::JointLimits> limits, Validity valid, PlannerOptions options);

  PlanResult plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal) const;
  // every configuration along the path, at the options' check density, is valid
  bool path_valid(const std::vector<Eigen::VectorXd>& path) const;
  // how many equal steps the straight motion a -> b is checked in (at least 1)
  int checks_between(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  // is q valid (the caller's validity)
  bool valid(const Eigen::VectorXd& q) const { return valid_(q); }

  static bool known_planner(const std::string& name);

 private:
  std::vector<robot::JointLimits> limits_;
  Validity valid_;
  PlannerOptions options_;
};

}  // namespace plan
