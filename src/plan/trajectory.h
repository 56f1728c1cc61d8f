// A piecewise-linear joint-space path timed within the joints' speed and acceleration
// limits. The arm stops at every vertex of the path (no blending), so the timed motion stays
// exactly on the path that was checked for collisions; along each straight segment the path
// parameter follows the time-optimal profile from rest to rest: a trapezoid (accelerate at the
// limit, cruise at the speed limit, decelerate), or a triangle when the segment is too short
// to reach full speed. The slowest joint of a segment sets its limits, the others follow in
// proportion.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace plan {

// the reference at one instant: positions, velocities and accelerations of every joint
struct TrajectorySample {
  Eigen::VectorXd q, qd, qdd;
};

class TimedPath {
 public:
  // `path`: start ... goal, one point a joint vector (points repeated in a row are dropped);
  // `vmax`, `amax`: per joint, > 0. Throws std::invalid_argument on sizes or limits
  TimedPath(const std::vector<Eigen::VectorXd>& path, Eigen::VectorXd vmax, Eigen::VectorXd amax);

  double duration() const { return duration_; }
  // the reference at time t (clamped to [0, duration])
  TrajectorySample sample(double t) const;
  // the vertices the arm stops at: start ... goal
  const std::vector<Eigen::VectorXd>& waypoints() const { return points_; }
  // the time the arm reaches waypoint k
  double arrival(int k) const;
  // what is left of the path at time t: the reference there, then the waypoints still ahead
  std::vector<Eigen::VectorXd> remaining(double t) const;

  // braking: stopping at the deceleration limit from time t_brake, along the segment the arm
  // is on (it always stops before the segment's end). The time it takes, and the reference
  // tau seconds after braking began (clamped to the stop)
  double braking_time(double t_brake) const;
  TrajectorySample braking(double t_brake, double tau) const;

  // the rest-to-rest time of one straight move dq: the analytic trapezoid (or triangle)
  static double segment_time(const Eigen::VectorXd& dq, const Eigen::VectorXd& vmax,
                             const Eigen::VectorXd& amax);

 private:
  struct Segment {
    Eigen::VectorXd q0, dq;   // from q0 to q0 + dq, path parameter u in [0, 1]
    double t0 = 0.0;          // start time
    double T = 0.0;           // duration
    double v = 0.0, a = 0.0;  // peak speed and acceleration of u
    double ta = 0.0;          // time spent accelerating (and decelerating)
  };
  // the segment at time t and u, du/dt, d2u/dt2 there
  int segment_at(double t) const;
  static void profile(const Segment& s, double t, double& u, double& ud, double& udd);
  TrajectorySample at(const Segment& s, double u, double ud, double udd) const;

  std::vector<Eigen::VectorXd> points_;
  std::vector<Segment> segments_;
  Eigen::VectorXd vmax_, amax_;
  double duration_ = 0.0;
};

}  // namespace plan
