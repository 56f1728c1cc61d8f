// Internal to src/physical: what the files of PhysicalWorld share (the SDH-2's finger poses,
// pose helpers, the planning-time stopwatch). Not part of the layer's interface.
#pragma once

#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>
#include <string>

namespace physical::detail {

inline constexpr double kPi = 3.14159265358979323846;

// finger poses of the SDH-2 (rad): open wide, and closed as far as it goes
inline constexpr double kOpenProximal = -0.3, kOpenDistal = 0.3;
// the leg sits midway between finger 2 and fingers 1 and 3 when the hand is this far along
// the palm's x from it (finger 2 is on the palm's -x side, 1 and 3 on its +x side)
inline constexpr double kGraspShiftX = 0.016;
inline constexpr double kClosedProximal = 0.9, kClosedDistal = 0.8;
// spread wide, the fingertips upright 82 mm from the palm's axis: for a leg lying on the table
inline constexpr double kWideProximal = -0.6, kWideDistal = 0.6;
// an external torque above a joint's limit for this many physics steps in a row stops the arm
inline constexpr int kTorqueSteps = 4;
// a stretch whose rest is blocked by a change of the scene is planned again at most so often
inline constexpr int kMaxReplans = 3;
// a leg or the user's hand that moved this far since a route was checked: check it again
inline constexpr double kMovedM = 0.002, kMovedRad = 0.02;

// adds the wall-clock time of its scope to a sum: the robot's planning time
class WallTimer {
 public:
  explicit WallTimer(double& sum) : sum_(sum), t0_(std::chrono::steady_clock::now()) {}
  ~WallTimer() {
    sum_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  WallTimer(const WallTimer&) = delete;
  WallTimer& operator=(const WallTimer&) = delete;

 private:
  double& sum_;
  std::chrono::steady_clock::time_point t0_;
};

inline std::string fixed1(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", x);
  return b;
}

inline std::string rad(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", x);
  return b;
}

inline Eigen::Isometry3d at(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

// palm down (z to -z of the world), the palm's y along `along` (horizontal)
inline Eigen::Matrix3d palm_down(const Eigen::Vector3d& along) {
  Eigen::Vector3d y(along.x(), along.y(), 0.0);
  if (y.norm() < 1e-6) y = Eigen::Vector3d::UnitY();
  y.normalize();
  const Eigen::Vector3d z(0, 0, -1);
  Eigen::Matrix3d R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

}  // namespace physical::detail
