#include "robot/inverse_kinematics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace robot {

void pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double& position_m,
                double& rotation_rad) {
  position_m = (a.translation() - b.translation()).norm();
  rotation_rad = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

namespace {

// the 6-vector that moves `now` towards `goal`: position, then rotation vector, in the base
Eigen::Matrix<double, 6, 1> twist_error(const Eigen::Isometry3d& now,
                                        const Eigen::Isometry3d& goal) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = goal.translation() - now.translation();
  const Eigen::AngleAxisd aa(goal.linear() * now.linear().transpose());
  e.tail<3>() = aa.axis() * aa.angle();
  return e;
}

// a small deterministic generator for restart seeds
double next_unit(std::uint64_t& s) {
  s = s * 6364136223846793005ull + 1442695040888963407ull;
  return static_cast<double>(s >> 11) * 0x1.0p-53;
}

}  // namespace

double ik_damping(double sigma_min, const IkOptions& o) {
  if (sigma_min >= o.singular_threshold) return o.damping;
  // Maciejewski and Klein's rule: lambda^2 grows smoothly as sigma_min falls to zero
  const double f = 1.0 - (sigma_min / o.singular_threshold) * (sigma_min / o.singular_threshold);
  return std::sqrt(o.damping * o.damping + f * o.max_damping * o.max_damping);
}

Eigen::VectorXd bent_elbow_rest(const Chain& chain, double elbow_rad, double wrist_rad,
                                double margin_rad) {
  const int n = chain.size();
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i)
    q[i] = (chain.limits(i).lower + chain.limits(i).upper) / 2.0;
  if (n >= 4) q[3] += elbow_rad;
  if (n >= 6) q[5] += wrist_rad;
  for (int i = 0; i < n; ++i)
    q[i] = std::clamp(q[i], chain.limits(i).lower + margin_rad, chain.limits(i).upper - margin_rad);
  return q;
}

IkResult solve_ik(const Chain& chain, const Eigen::Isometry3d& goal, const Eigen::VectorXd& seed,
                  const IkOptions& o) {
  const int n = chain.size();
  Eigen::VectorXd lo(n), hi(n);
  for (int i = 0; i < n; ++i) {
    lo[i] = chain.limits(i).lower + o.limit_margin_rad;
    hi[i] = chain.limits(i).upper - o.limit_margin_rad;
  }
  const Eigen::VectorXd rest = o.rest.size() == n ? o.rest : Eigen::VectorXd((lo + hi) / 2.0);

  IkResult best;
  best.position_error_m = best.rotation_error_rad = INFINITY;
  int rejected = 0;  // solutions the accept test turned down
  std::uint64_t rng = 0x9E3779B97F4A7C15ull;
  auto score = [&](const IkResult& r) { return r.position_error_m + 0.1 * r.rotation_error_rad; };

  for (int attempt = 0; attempt < o.restarts + 2; ++attempt) {
    // seeds: the given one, the rest posture, then spread over the usable range
    Eigen::VectorXd q(n);
    if (attempt == 0 && seed.size() == n)
      q = seed;
    else if (attempt <= 1)
      q = rest;
    else
      for (int i = 0; i < n; ++i) q[i] = lo[i] + (hi[i] - lo[i]) * next_unit(rng);
    q = q.cwiseMax(lo).cwiseMin(hi);

    IkResult r;
    for (int it = 0; it < o.max_iterations; ++it) {
      ++best.iterations;
      const Eigen::Isometry3d X = chain.forward(q);
      pose_error(X, goal, r.position_error_m, r.rotation_error_rad);
      if (r.position_error_m < o.position_tolerance_m &&
          r.rotation_error_rad < o.rotation_tolerance_rad) {
        // reached; a rejected solution sends the search on to the next seed
        r.reached = !o.accept || o.accept(q);
        if (!r.reached) ++rejected;
        break;
      }
      // damped least squares step, plus the rest posture in the null space
      const Jacobian J = chain.jacobian(q);
      const double sigma_min = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().minCoeff();
      // the extra damping guards the large steps; it fades as the goal nears (within 5 cm),
      // so that a goal at a singular posture is still reached exactly
      const Eigen::Matrix<double, 6, 1> e = twist_error(X, goal);
      const double fade = std::min(1.0, e.norm() / 0.05);
      const double lambda = o.damping + (ik_damping(sigma_min, o) - o.damping) * fade;
      const Eigen::Matrix<double, 6, 6> JJt =
          J * J.transpose() + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity();
      const Eigen::MatrixXd Jpinv =
          J.transpose() * JJt.ldlt().solve(Eigen::Matrix<double, 6, 6>::Identity());
      Eigen::VectorXd dq = Jpinv * e;
      const Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n) - Jpinv * J;
      dq += N * (o.null_gain * (rest - q));
      const double m = dq.cwiseAbs().maxCoeff();
      if (m > o.max_step_rad) dq *= o.max_step_rad / m;
      q = (q + dq).cwiseMax(lo).cwiseMin(hi);
    }
    r.q = q;
    if (r.reached) {
      const int iterations = best.iterations;
      best = r;
      best.iterations = iterations;
      return best;
    }
    if (score(r) < score(best)) {
      const int iterations = best.iterations;
      best = r;
      best.iterations = iterations;
    }
  }
  if (rejected > 0) {
    best.message = "every solution found (" + std::to_string(rejected) +
                   ") was turned down, e.g. in collision";
    return best;
  }
  best.message = "unreachable within the usable joint limits: best " +
                 std::to_string(best.position_error_m * 1000.0) + " mm, " +
                 std::to_string(best.rotation_error_rad * 180.0 / 3.14159265358979323846) +
                 " deg off";
  return best;
}

}  // namespace robot
