#include "plan/arm_planner.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace plan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// OMPL draws its samples from a process-wide seed: set once, so a run is replayable
void seed_ompl_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(20190201);
  });
}

}  // namespace

bool ArmPlanner::known_planner(const std::string& n) {
  return n == "rrt_connect" || n == "rrt" || n == "prm" || n == "kpiece";
}

ArmPlanner::ArmPlanner(std::vector<robot::JointLimits> limits, Validity valid,
                       PlannerOptions options)
    : limits_(std::move(limits)), valid_(std::move(valid)), options_(std::move(options)) {
  if (!known_planner(options_.planner))
    throw std::invalid_argument("planner '" + options_.planner +
                                "': expected rrt_connect, rrt, prm or kpiece");
  if (!(options_.time_budget_s > 0.0)) throw std::invalid_argument("time budget must be > 0");
}

bool ArmPlanner::path_valid(const std::vector<Eigen::VectorXd>& path, double res) const {
  if (path.empty()) return false;
  if (!valid_(path.front())) return false;
  for (size_t k = 1; k < path.size(); ++k) {
    const Eigen::VectorXd d = path[k] - path[k - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / res)));
    for (int s = 1; s <= n; ++s)
      if (!valid_(path[k - 1] + d * (static_cast<double>(s) / n))) return false;
  }
  return true;
}

PlanResult ArmPlanner::plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal) const {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  PlanResult r;
  const int n = static_cast<int>(limits_.size());
  if (start.size() != n || goal.size() != n) throw std::invalid_argument("plan: wrong size");
  for (int i = 0; i < n; ++i)
    if (!limits_[i].contains(goal[i])) {
      r.message = "the goal is outside the joint limits";
      r.planning_s = elapsed();
      return r;
    }
  if (!valid_(goal)) {
    r.message = "the goal configuration is in collision";
    r.planning_s = elapsed();
    return r;
  }
  // the straight path first: most motions need no search
  if (path_valid({start, goal}, options_.resolution_rad)) {
    r.solved = r.straight = true;
    r.path = {start, goal};
    r.planning_s = elapsed();
    return r;
  }
  seed_ompl_once();
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (int i = 0; i < n; ++i) {
    bounds.setLow(i, limits_[i].lower);
    bounds.setHigh(i, limits_[i].upper);
  }
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([&](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = v->values[i];
    return valid_(q);
  });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(
      options_.resolution_rad / space->getMaximumExtent());
  ob::ScopedState<> s0(space), s1(space);
  for (int i = 0; i < n; ++i) {
    s0[i] = start[i];
    s1[i] = goal[i];
  }
  ss.setStartAndGoalStates(s0, s1);
  const auto si = ss.getSpaceInformation();
  if (options_.planner == "rrt")
    ss.setPlanner(std::make_shared<og::RRT>(si));
  else if (options_.planner == "prm")
    ss.setPlanner(std::make_shared<og::PRM>(si));
  else if (options_.planner == "kpiece")
    ss.setPlanner(std::make_shared<og::KPIECE1>(si));
  else
    ss.setPlanner(std::make_shared<og::RRTConnect>(si));
  const ob::PlannerStatus status = ss.solve(options_.time_budget_s);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    r.message = std::string("no collision-free path found (") + status.asString() + ")";
    r.planning_s = elapsed();
    return r;
  }
  // simplified until nothing more comes off, not for a time: a time-bounded simplification
  // would give a different path on a busier machine, and the run would not replay
  if (options_.simplify) ss.getPathSimplifier()->simplifyMax(ss.getSolutionPath());
  og::PathGeometric& p = ss.getSolutionPath();
  for (std::size_t k = 0; k < p.getStateCount(); ++k) {
    const auto* v =
        p.getState(static_cast<unsigned>(k))->as<ob::RealVectorStateSpace::StateType>();
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = v->values[i];
    r.path.push_back(q);
  }
  r.solved = true;
  r.planning_s = elapsed();
  return r;
}

}  // namespace plan
