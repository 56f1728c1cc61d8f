// The detector's names and geometry (vision/gesture_detector.h): the gestures' names, the
// pinhole camera, a ray cut with the table plane, a mask's median-depth point and the
// direction towards the user.
#include <algorithm>
#include <vector>

#include "vision/detector_model.h"

namespace vision {

using Eigen::Vector3d;
using detail::kNames;

const char* gesture_name(int g) {
  if (g >= 0 && g < kGestures) return kNames[g];
  return "none";
}

std::optional<int> gesture_from_name(std::string_view name) {
  if (name == "none") return kNone;
  for (int g = 0; g < kGestures; ++g)
    if (name == kNames[g]) return g;
  return std::nullopt;
}

Eigen::Vector3d PinholeCamera::unproject(double u, double v, double z) const {
  return X_WC * Vector3d((u - cx) / fx * z, (v - cy) / fy * z, z);
}

std::optional<Eigen::Vector3d> PinholeCamera::project(const Eigen::Vector3d& p_W) const {
  const Vector3d p = X_WC.inverse() * p_W;
  if (p.z() <= 0) return std::nullopt;
  return Vector3d(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy, p.z());
}

std::optional<Eigen::Vector3d> intersect_plane_z(const Eigen::Vector3d& origin,
                                                 const Eigen::Vector3d& dir, double height) {
  if (std::abs(dir.z()) < 1e-9) return std::nullopt;
  const double t = (height - origin.z()) / dir.z();
  if (!(t > 0)) return std::nullopt;
  return origin + t * dir;
}

std::optional<Eigen::Vector3d> median_point(const cv::Mat& depth_m, const cv::Mat& mask,
                                            const PinholeCamera& cam) {
  std::vector<float> zs;
  double su = 0, sv = 0;
  for (int r = 0; r < mask.rows; ++r)
    for (int c = 0; c < mask.cols; ++c) {
      const float z = depth_m.at<float>(r, c);
      if (mask.at<uchar>(r, c) && z > 0) {
        zs.push_back(z);
        su += c;
        sv += r;
      }
    }
  if (zs.empty()) return std::nullopt;
  const double n = static_cast<double>(zs.size());
  std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
  return cam.unproject(su / n, sv / n, zs[zs.size() / 2]);
}

namespace detail {

// (declared, with what it does, in detector_model.h)
Toward toward_user(const PinholeCamera& cam, const DetectorOptions& opt) {
  Toward t;
  t.fx = cam.fx, t.fy = cam.fy, t.cx = cam.cx, t.cy = cam.cy;
  if (!opt.face_W) return t;
  Vector3d h = *opt.face_W - cam.X_WC.translation();
  h.z() = 0;
  if (h.norm() < 0.2) return t;
  t.face = h.norm();
  const Vector3d g = cam.X_WC.linear().transpose() * (h / t.face);
  t.gx = g.x(), t.gy = g.y(), t.gz = g.z();
  t.known = true;
  return t;
}

}  // namespace detail

}  // namespace vision
