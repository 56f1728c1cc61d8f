#include "plan/arm_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace plan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// a 32-bit seed for an OMPL stream: the query's seed, mixed with the stream's name
std::uint_fast32_t stream_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<std::uint_fast32_t>((z ^ (z >> 32)) & 0xFFFFFFFFu);
}

// OMPL's samplers, planners and simplifier each own an RNG seeded from a process-wide
// generator; these take the query's seed instead, so that a second query in the same
// process plans as a first one would
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};
template <class Planner>
class Seeded : public Planner {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : Planner(si) {
    this->rng_.setLocalSeed(seed);
  }
};
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

// OMPL's motions checked at the planner's own density (not OMPL's L2 spacing in joint
// space), so that a path OMPL finds passes path_valid()
class DenseMotionValidator : public ob::MotionValidator {
 public:
  DenseMotionValidator(const ob::SpaceInformationPtr& si, const ArmPlanner& planner, int n)
      : ob::MotionValidator(si), planner_(planner), n_(n) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    std::pair<ob::State*, double> unused{nullptr, 0.0};
    return checkMotion(s1, s2, unused);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const Eigen::VectorXd a = vec(s1), b = vec(s2);
    const int n = planner_.checks_between(a, b);
    for (int k = 1; k <= n; ++k) {
      const double f = static_cast<double>(k) / n;
      if (!planner_.valid(a + (b - a) * f)) {
        last_valid.second = static_cast<double>(k - 1) / n;
        if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, last_valid.second,
                                                                 last_valid.first);
        ++invalid_;
        return false;
      }
    }
    ++valid_;
    return true;
  }

 private:
  Eigen::VectorXd vec(const ob::State* s) const {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    Eigen::VectorXd q(n_);
    for (int i = 0; i < n_; ++i) q[i] = v->values[i];
    return q;
  }
  const ArmPlanner& planner_;
  int n_;
};

}  // namespace

bool ArmPlanner::known_planner(const std::string& n) {
  return n == "rrt_connect" || n == "rrt" || n == "kpiece";
}

ArmPlanner::ArmPlanner(std::vector<robot::JointLimits> limits, Validity valid,
                       PlannerOptions options)
    : limits_(std::move(limits)), valid_(std::move(valid)), options_(std::move(options)) {
  if (!known_planner(options_.planner))
    throw std::invalid_argument("planner '" + options_.planner +
                                "': expected rrt_connect, rrt or kpiece");
  if (!(options_.time_budget_s > 0.0)) throw std::invalid_argument("time budget must be > 0");
  if (options_.max_iterations < 1) throw std::invalid_argument("max_iterations must be >= 1");
  if (!options_.reach_m.empty() && options_.reach_m.size() != limits_.size())
    throw std::invalid_argument("reach_m: expected one reach per joint");
  if (!(options_.check_step_m > 0.0) || !(options_.resolution_rad > 0.0))
    throw std::invalid_argument("check spacing must be > 0");
}

int ArmPlanner::checks_between(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  const Eigen::VectorXd d = (b - a).cwiseAbs();
  double n = 0.0;
  if (options_.reach_m.empty()) {
    n = d.maxCoeff() / options_.resolution_rad;
  } else {
    // a point at distance r from a joint's axis moves at most r * |dq| when it turns: the
    // sum over the joints bounds how far any point moves
    for (int i = 0; i < d.size(); ++i) n += options_.reach_m[i] * d[i];
    n /= options_.check_step_m;
  }
  return std::max(1, static_cast<int>(std::ceil(n - 1e-9)));
}

bool ArmPlanner::path_valid(const std::vector<Eigen::VectorXd>& path) const {
  if (path.empty()) return false;
  if (!valid_(path.front())) return false;
  for (size_t k = 1; k < path.size(); ++k) {
    const Eigen::VectorXd d = path[k] - path[k - 1];
    const int n = checks_between(path[k - 1], path[k]);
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
  if (!valid_(start)) {
    r.message = "the arm's present configuration is in collision";
    r.planning_s = elapsed();
    return r;
  }
  if (!valid_(goal)) {
    r.message = "the goal configuration is in collision";
    r.planning_s = elapsed();
    return r;
  }
  // the straight path first: most motions need no search
  if (path_valid({start, goal})) {
    r.solved = r.straight = true;
    r.path = {start, goal};
    r.planning_s = elapsed();
    return r;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (int i = 0; i < n; ++i) {
    bounds.setLow(i, limits_[i].lower);
    bounds.setHigh(i, limits_[i].upper);
  }
  space->setBounds(bounds);
  const std::uint64_t seed = options_.seed;
  space->setStateSamplerAllocator([seed](const ob::StateSpace* sp) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(sp, stream_seed(seed, 0));
  });
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([&](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = v->values[i];
    return valid_(q);
  });
  const auto si = ss.getSpaceInformation();
  si->setMotionValidator(std::make_shared<DenseMotionValidator>(si, *this, n));
  ob::ScopedState<> s0(space), s1(space);
  for (int i = 0; i < n; ++i) {
    s0[i] = start[i];
    s1[i] = goal[i];
  }
  ss.setStartAndGoalStates(s0, s1);
  const std::uint_fast32_t planner_seed = stream_seed(seed, 1);
  if (options_.planner == "rrt")
    ss.setPlanner(std::make_shared<Seeded<og::RRT>>(si, planner_seed));
  else if (options_.planner == "kpiece")
    ss.setPlanner(std::make_shared<Seeded<og::KPIECE1>>(si, planner_seed));
  else
    ss.setPlanner(std::make_shared<Seeded<og::RRTConnect>>(si, planner_seed));
  // iterations end the search; the wall clock only as a safety net
  ob::IterationTerminationCondition iterations(static_cast<unsigned>(options_.max_iterations));
  const ob::PlannerTerminationCondition capped =
      ob::timedPlannerTerminationCondition(options_.time_budget_s);
  const ob::PlannerTerminationCondition counted = iterations;
  const ob::PlannerStatus status = ss.solve(ob::plannerOrTerminationCondition(counted, capped));
  r.iterations = static_cast<int>(iterations.getTimesCalled());
  r.time_capped = r.iterations < options_.max_iterations && capped();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    r.message = std::string("no collision-free path found (") + status.asString() + ", " +
                std::to_string(r.iterations) + " iterations" +
                (r.time_capped ? ", stopped by the time budget" : "") + ")";
    r.planning_s = elapsed();
    return r;
  }
  // simplified until nothing more comes off, not for a time: a time-bounded simplification
  // would give a different path on a busier machine, and the run would not replay
  if (options_.simplify) SeededSimplifier(si, stream_seed(seed, 2)).simplifyMax(ss.getSolutionPath());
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
