#include "robot/gaze.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace robot {

double gaze_error(const Eigen::Isometry3d& X_WC, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d d = (p_W - X_WC.translation()).normalized();
  const double c = std::clamp(X_WC.linear().col(2).dot(d), -1.0, 1.0);
  return std::acos(c);
}

HeadGaze::HeadGaze(const RobotModel& model, const std::string& camera_link,
                   const std::string& right_pan_joint, const std::string& right_camera_link)
    : chain_(model, model.link_name(model.root()), camera_link),
      right_(model, model.link_name(model.root()), right_camera_link),
      right_pan_dof_(model.dof_of(right_pan_joint)),
      right_pan_limits_(model.joints()[model.joint(right_pan_joint)].limits) {}

GazeResult HeadGaze::look_at(const Eigen::VectorXd& q_model, const Eigen::Vector3d& p_W) const {
  constexpr double kTolerance = 0.5 * 3.14159265358979323846 / 180.0;
  GazeResult r;
  r.q = q_model;
  const int n = chain_.size();
  Eigen::VectorXd q = chain_.gather(q_model);

  // the neck does most of the turning, the eyes the rest (weights of the damped solve)
  Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
  for (int i = 0; i < n; ++i)
    if (chain_.joint_name(i).find("eye") != std::string::npos) w[i] = 0.4;
  const Eigen::MatrixXd W = w.asDiagonal();

  for (int it = 0; it < 100; ++it) {
    const Eigen::Isometry3d X = chain_.forward(q);
    r.error_rad = gaze_error(X, p_W);
    // the image stays upright: the camera's x axis (image right) horizontal
    const Eigen::Vector3d x = X.linear().col(0), y = X.linear().col(1), z = X.linear().col(2);
    const double tilt = x.z();
    if (r.error_rad < kTolerance * 0.2 && std::abs(tilt) < 1e-3) break;
    // rotate the optical axis z onto the target direction d: dtheta = z x d
    const Eigen::Vector3d d = (p_W - X.translation()).normalized();
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    if (r.error_rad > 1e-12) e = z.cross(d).normalized() * r.error_rad;
    // and about the optical axis until x is level again (a turn a about z moves x by a y)
    if (std::abs(y.z()) > 0.1) e += z * std::clamp(-tilt / y.z(), -0.2, 0.2);
    const Eigen::MatrixXd Jw = chain_.jacobian(q).bottomRows<3>();
    const Eigen::Matrix3d A = Jw * W * Jw.transpose() + 1e-4 * Eigen::Matrix3d::Identity();
    Eigen::VectorXd dq = W * Jw.transpose() * A.ldlt().solve(e);
    // keep the head upright: a small pull of every joint towards zero in the null space
    dq -= 0.02 * (Eigen::MatrixXd::Identity(n, n) - W * Jw.transpose() * A.ldlt().solve(Jw)) * q;
    for (int i = 0; i < n; ++i) q[i] = chain_.limits(i).clamp(q[i] + dq[i]);
  }
  chain_.scatter(q, r.q);

  // vergence: the right eye's pan that points its camera at the target
  for (int it = 0; it < 20; ++it) {
    const Eigen::Isometry3d Xr = right_.forward(right_.gather(r.q));
    const Eigen::Vector3d p_C = Xr.inverse() * p_W;  // camera frame: x right, z forward
    const double dpan = std::atan2(p_C.x(), p_C.z());
    // the pan axis (eye z, up) turns the optical axis to the left for positive angles
    r.q[right_pan_dof_] = right_pan_limits_.clamp(r.q[right_pan_dof_] - dpan);
    if (std::abs(dpan) < 1e-6) break;
  }

  r.error_rad = gaze_error(chain_.forward(q), p_W);
  r.reached = r.error_rad < kTolerance;
  if (!r.reached)
    r.message = "target out of the head's reach: " +
                std::to_string(r.error_rad * 180.0 / 3.14159265358979323846) + " deg off";
  return r;
}

}  // namespace robot
