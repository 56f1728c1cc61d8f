// Robin's hand layout and mass model (issue 18): the SDH-2's fingers where its data sheet
// puts them, and RobotModel's inverse dynamics against what mechanics requires of it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "robot/robot_model.h"

namespace {

const robot::RobotModel& robin() {
  static const robot::RobotModel m =
      robot::RobotModel::load(std::string(PILSIM_SOURCE_DIR) + "/assets/robots/robin.urdf");
  return m;
}

// issue 18, item 5: the finger bases on the corners of a 66 mm equilateral triangle
// (circumradius 38.1 mm; they were on a 33 mm circle), 74.5 mm above the palm, and each
// proximal axis 16.5 mm above its base (it was on it)
TEST(SdhHand, TheFingersSitWhereTheDataSheetPutsThem) {
  const auto& m = robin();
  const std::vector<Eigen::Isometry3d> X = m.link_poses(m.zero());
  const Eigen::Isometry3d palm_inv = X[m.link("left_sdh_palm")].inverse();
  std::vector<Eigen::Vector3d> base;
  for (int f = 1; f <= 3; ++f) {
    const std::string p = "left_sdh_f" + std::to_string(f) + "_";
    const Eigen::Vector3d b = palm_inv * X[m.link(p + "base")].translation();
    EXPECT_NEAR(std::hypot(b.x(), b.y()), 0.066 / std::sqrt(3.0), 1e-6) << f;
    EXPECT_NEAR(b.z(), 0.0745, 1e-9) << f;
    base.push_back(b);
    // the proximal axis: 16.5 mm further out along the palm's axis
    const Eigen::Vector3d prox = palm_inv * X[m.link(p + "proximal")].translation();
    EXPECT_NEAR((prox - b).norm(), 0.0165, 1e-9) << f;
    EXPECT_NEAR(prox.z() - b.z(), 0.0165, 1e-9) << f;
  }
  for (int i = 0; i < 3; ++i) EXPECT_NEAR((base[i] - base[(i + 1) % 3]).norm(), 0.066, 1e-6);
}

Eigen::VectorXd random_q(std::mt19937_64& g) {
  const auto& m = robin();
  Eigen::VectorXd q = m.zero();
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int d = 0; d < m.num_dofs(); ++d) q[d] = u(g);
  return q;
}

// the potential energy of every link's weight (and a load's)
double potential(const Eigen::VectorXd& q, const robot::PointLoad& load) {
  const auto& m = robin();
  const std::vector<Eigen::Isometry3d> X = m.link_poses(q);
  double v = 0.0;
  for (int l = 0; l < m.num_links(); ++l)
    v += m.geometry(l).mass * 9.81 * (X[l] * m.geometry(l).X_LI.translation()).z();
  if (load.mass > 0.0) v += load.mass * 9.81 * (X[load.link] * load.p_L).z();
  return v;
}

// the torques that hold the robot still are the gradient of its potential energy
TEST(InverseDynamics, HoldingTorquesAreTheGradientOfThePotentialEnergy) {
  const auto& m = robin();
  std::mt19937_64 g(18);
  const robot::PointLoad leg{m.link("left_sdh_palm"), {0.0, 0.0, 0.2}, 0.3};
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = random_q(g);
    const Eigen::VectorXd tau = m.gravity_torques(q, {0, 0, -9.81}, leg);
    for (int d = 0; d < m.num_dofs(); ++d) {
      Eigen::VectorXd a = q, b = q;
      a[d] -= 1e-6;
      b[d] += 1e-6;
      const double grad = (potential(b, leg) - potential(a, leg)) / 2e-6;
      EXPECT_NEAR(tau[d], grad, 1e-5 + 1e-6 * std::abs(grad)) << m.dof(d).name;
    }
  }
  // the arm's shoulder carries tens of newton metres held out
  Eigen::VectorXd out = m.zero();
  out[m.dof_of("left_a2")] = -1.4;
  EXPECT_GT(std::abs(m.gravity_torques(out, {0, 0, -9.81})[m.dof_of("left_a2")]), 20.0);
}

// without gravity, the torques are M(q) qdd + c(q, qd): the mass matrix (its columns the
// torques of unit accelerations from rest) is symmetric and positive definite, and the
// power the joints put in is the rate of change of the kinetic energy 1/2 qd' M qd
TEST(InverseDynamics, TheMassMatrixIsSymmetricAndPowerIsTheRateOfKineticEnergy) {
  const auto& m = robin();
  const int n = m.num_dofs();
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  auto mass_matrix = [&](const Eigen::VectorXd& q) {
    Eigen::MatrixXd M(n, n);
    for (int d = 0; d < n; ++d)
      M.col(d) = m.inverse_dynamics(q, m.zero(), Eigen::VectorXd::Unit(n, d), none);
    return M;
  };
  std::mt19937_64 g(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q0 = random_q(g);
    Eigen::VectorXd v = m.zero(), a = m.zero();
    for (int d = 0; d < n; ++d) {
      v[d] = u(g);
      a[d] = u(g);
    }
    const Eigen::MatrixXd M = mass_matrix(q0);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
    // along q(t) = q0 + v t + a t^2 / 2, at t = 0.1
    auto state = [&](double t, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
      q = q0 + v * t + 0.5 * a * t * t;
      qd = v + a * t;
    };
    auto kinetic = [&](double t) {
      Eigen::VectorXd q, qd;
      state(t, q, qd);
      return 0.5 * qd.dot(mass_matrix(q) * qd);
    };
    Eigen::VectorXd q, qd;
    state(0.1, q, qd);
    const double power = m.inverse_dynamics(q, qd, a, none).dot(qd);
    const double rate = (kinetic(0.1 + 1e-5) - kinetic(0.1 - 1e-5)) / 2e-5;
    EXPECT_NEAR(power, rate, 1e-6 + 1e-5 * std::abs(rate));
    EXPECT_GT(std::abs(rate), 1e-3) << "the test moves the robot";
  }
}

}  // namespace
