// A pinhole camera in OpenCV's convention: the camera frame has x right, y down and z along
// the optical axis; pixel (u, v) has its centre at integer coordinates, (0, 0) top left.
// Depth is the z of a point in the camera frame, in metres.
#pragma once

#include <Eigen/Geometry>
#include <optional>

namespace render {

struct Intrinsics {
  int width = 640;
  int height = 480;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double near_m = 0.05, far_m = 20.0;

  // square pixels, the principal point at the image centre; hfov in degrees
  static Intrinsics from_hfov(int width, int height, double hfov_deg);
  double hfov_deg() const;
};

struct Camera {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  Intrinsics K;

  // the pixel a world point lands on and its depth; nullopt behind the camera
  std::optional<Eigen::Vector3d> project(const Eigen::Vector3d& p_W) const;  // (u, v, depth)
  // the world point at pixel (u, v) and depth z
  Eigen::Vector3d unproject(double u, double v, double depth) const;
  // the OpenGL view and projection matrices that match project()
  Eigen::Matrix4f view_matrix() const;
  Eigen::Matrix4f projection_matrix() const;

  // a camera at `eye` looking at `target`, with world +z up in the image
  static Camera look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Intrinsics& K);
};

}  // namespace render
