#include "render/camera.h"

#include <cmath>
#include <stdexcept>

namespace render {

Intrinsics Intrinsics::from_hfov(int width, int height, double hfov_deg) {
  if (width <= 0 || height <= 0 || !(hfov_deg > 1.0 && hfov_deg < 179.0))
    throw std::invalid_argument("camera: expected a positive size and 1 < hfov < 179 degrees");
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = 0.5 * width / std::tan(0.5 * hfov_deg * M_PI / 180.0);
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

double Intrinsics::hfov_deg() const { return 2.0 * std::atan(0.5 * width / fx) * 180.0 / M_PI; }

std::optional<Eigen::Vector3d> Camera::project(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p = X_WC.inverse() * p_W;
  if (p.z() <= 1e-9) return std::nullopt;
  return Eigen::Vector3d(K.fx * p.x() / p.z() + K.cx, K.fy * p.y() / p.z() + K.cy, p.z());
}

Eigen::Vector3d Camera::unproject(double u, double v, double depth) const {
  const Eigen::Vector3d p((u - K.cx) / K.fx * depth, (v - K.cy) / K.fy * depth, depth);
  return X_WC * p;
}

Eigen::Matrix4f Camera::view_matrix() const {
  // world -> OpenCV camera frame -> OpenGL eye frame (y up, looking down -z)
  Eigen::Matrix4d cv_to_gl = Eigen::Matrix4d::Identity();
  cv_to_gl(1, 1) = -1;
  cv_to_gl(2, 2) = -1;
  return (cv_to_gl * X_WC.inverse().matrix()).cast<float>();
}

Eigen::Matrix4f Camera::projection_matrix() const {
  // window x = u + 0.5 and window y (from the bottom) = height - (v + 0.5), so that pixel
  // centres at integer (u, v) land on OpenGL's pixel centres
  const double W = K.width, H = K.height, n = K.near_m, f = K.far_m;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * K.fx / W;
  P(0, 2) = 1.0 - 2.0 * (K.cx + 0.5) / W;
  P(1, 1) = 2.0 * K.fy / H;
  P(1, 2) = 2.0 * (K.cy + 0.5) / H - 1.0;
  P(2, 2) = -(f + n) / (f - n);
  P(2, 3) = -2.0 * f * n / (f - n);
  P(3, 2) = -1.0;
  return P.cast<float>();
}

Camera Camera::look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Intrinsics& K) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Camera c;
  c.K = K;
  c.X_WC.linear().col(0) = x;
  c.X_WC.linear().col(1) = y;
  c.X_WC.linear().col(2) = z;
  c.X_WC.translation() = eye;
  return c;
}

}  // namespace render
